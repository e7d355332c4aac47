#include "lib/model/package_path.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace eigenhand::model {
namespace fs = std::filesystem;

namespace {

// The <name> a package.xml in `dir` gives, or "" (no file, no name).
std::string package_xml_name(const fs::path& dir) {
  std::ifstream in(dir / "package.xml");
  if (!in) return "";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = text.find("<name>");
  if (open == std::string::npos) return "";
  const auto start = open + 6, close = text.find("</name>", start);
  if (close == std::string::npos) return "";
  std::string name = text.substr(start, close - start);
  name.erase(0, name.find_first_not_of(" \t\r\n"));
  name.erase(name.find_last_not_of(" \t\r\n") + 1);
  return name;
}

bool is_package(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  const std::string xml = package_xml_name(dir);
  return xml.empty() ? fs::weakly_canonical(dir, ec).filename() == name : xml == name;
}

}  // namespace

std::vector<std::string> package_search_path(const std::vector<std::string>& given, const char* ros_package_path) {
  std::vector<std::string> out;
  for (const auto& g : given)
    if (!g.empty()) out.push_back(g);
  if (ros_package_path) {
    const std::string s = ros_package_path;
    for (std::size_t a = 0; a <= s.size();) {
      const std::size_t b = std::min(s.find(':', a), s.size());
      if (b > a) out.push_back(s.substr(a, b - a));
      a = b + 1;
    }
  }
  return out;
}

bool is_package_uri(const std::string& uri) { return uri.rfind("package://", 0) == 0; }

std::string resolve_package_uri(const std::string& uri, const std::vector<std::string>& search_path) {
  const std::string rest = uri.substr(10);
  const auto slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  if (name.empty() || name == "." || name == "..")
    throw std::invalid_argument("mesh '" + uri + "': no package name after package://");
  std::error_code ec;
  for (const auto& d : search_path) {
    const fs::path dir(d);
    fs::path found;
    if (is_package(dir, name)) found = dir;
    else if (fs::is_directory(dir / name, ec)) found = dir / name;
    else if (fs::is_directory(dir, ec)) {
      std::vector<fs::path> subs;  // sorted: the same folder wins on every machine
      for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (fs::is_directory(it->path(), ec)) subs.push_back(it->path());
      std::sort(subs.begin(), subs.end());
      for (const auto& sub : subs)
        if (package_xml_name(sub) == name) {
          found = sub;
          break;
        }
    }
    if (!found.empty()) return (found / inside).string();
  }
  std::string searched;
  for (const auto& d : search_path) searched += (searched.empty() ? "" : ", ") + d;
  throw std::invalid_argument("mesh '" + uri + "': package '" + name + "' not found (searched: " +
                              (searched.empty() ? "no folders" : searched) +
                              "); give --package-path DIR, DIR holding the package folder '" + name +
                              "' (or being it), or set ROS_PACKAGE_PATH");
}

}  // namespace eigenhand::model
