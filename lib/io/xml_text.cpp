#include "lib/io/xml_text.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/io/input_error.hpp"

namespace eigenhand::io {
namespace fs = std::filesystem;

std::string pad_for_tinyxml(std::string text) {
  text.append(kTinyXmlPadding, '\0');
  return text;
}

std::string read_xml_text(const std::string& path) {
  // Checked here, not left to urdf::parseURDFFile: its stream throws
  // std::ios_base::failure on a folder, and fs::exists throws on a name too
  // long (hardening).
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, 0, "cannot open file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, 0, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();  // an empty file inserts nothing (and sets failbit): urdfdom then refuses it
  return pad_for_tinyxml(std::move(text).str());
}

}  // namespace eigenhand::io
