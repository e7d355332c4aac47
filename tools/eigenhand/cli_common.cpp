#include "tools/eigenhand/cli_common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include "lib/io/input_error.hpp"

namespace eigenhand::cli {

std::string data_path(const std::string& relative) {
  return (std::filesystem::path(EIGENHAND_DATA_DIR) / relative).string();
}

namespace {

bool spells_nan(std::string w) {
  if (!w.empty() && (w[0] == '+' || w[0] == '-')) w.erase(0, 1);
  for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return w == "nan" || w.rfind("nan(", 0) == 0;
}

}  // namespace

int refuse_nan_arguments(int argc, char** argv) {
  std::string option;  // the last option word before this one
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    const auto eq = word.find('=');
    const bool is_option = word.size() > 1 && word[0] == '-' && !std::isdigit(static_cast<unsigned char>(word[1])) && word[1] != '.' &&
                           !spells_nan(word) && word.rfind("-inf", 0) != 0;
    if (is_option) {
      option = word.substr(0, eq);
      if (word.rfind("--", 0) != 0 || eq == std::string::npos) continue;
      word = word.substr(eq + 1);  // --flag=value
    }
    for (std::size_t start = 0;;) {  // CLI11 also splits "x,y,z"
      const std::size_t comma = word.find(',', start);
      if (spells_nan(word.substr(start, comma == std::string::npos ? std::string::npos : comma - start))) {
        std::cerr << "error: " << (option.empty() ? "argument '" + std::string(argv[i]) + "'" : option + " '" + word + "'")
                  << ": NaN is not a number any option accepts\n";
        return kBadInput;
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return kOk;
}

std::string object_name(const std::string& mesh_path) { return std::filesystem::path(mesh_path).stem().string(); }

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const io::InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternal;
  }
}

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)), enabled_(!quiet && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::size_t done, std::size_t total) {
  if (!enabled_) return;
  static std::mutex mu;
  std::lock_guard<std::mutex> lock(mu);
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = done ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  std::fprintf(stderr, "\r[%s] %zu/%zu (%3.0f%%) ETA %.1fs   ", label_.c_str(), done, total,
               total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), p * static_cast<double>(v.size())))];
}

}  // namespace eigenhand::cli
