// The progress line of long runs on stderr (cli_common.hpp: Progress,
// --progress).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>

#include "tools/eigenhand/cli_common.hpp"

namespace eigenhand::cli {

namespace {
ProgressMode g_progress_mode = ProgressMode::automatic;  // set once by main() from --progress
std::mutex g_progress_mutex;
}  // namespace

void set_progress_mode(ProgressMode mode) { g_progress_mode = mode; }

ProgressMode progress_mode_from_string(const std::string& s) {
  if (s == "auto") return ProgressMode::automatic;
  if (s == "bar") return ProgressMode::bar;
  if (s == "lines") return ProgressMode::lines;
  if (s == "none") return ProgressMode::none;
  throw std::invalid_argument("--progress must be auto, bar, lines or none, got '" + s + "'");
}

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)),
      mode_(quiet ? ProgressMode::none
                  : g_progress_mode == ProgressMode::automatic ? (isatty(STDERR_FILENO) ? ProgressMode::bar : ProgressMode::lines)
                                                               : g_progress_mode),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string Progress::line(std::size_t done, std::size_t total, double elapsed) const {
  char eta[32] = "--";
  if (done > 0 && done <= total)
    std::snprintf(eta, sizeof eta, "%.1fs", elapsed * static_cast<double>(total - done) / static_cast<double>(done));
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%s] %zu/%zu (%3.0f%%) %.1fs, ETA %s", label_.c_str(), done, total,
                total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0, elapsed, eta);
  return buf;
}

void Progress::update(std::size_t done, std::size_t total) {
  if (mode_ == ProgressMode::none) return;
  std::lock_guard<std::mutex> lock(g_progress_mutex);
  done_ = std::max(done_, done);  // threads may report out of order
  total_ = total;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (mode_ == ProgressMode::bar) {
    if (done_ < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    std::fprintf(stderr, "\r%s   ", line(done_, total, elapsed).c_str());
    drawn_ = true;
  } else {
    const double since = std::chrono::duration<double>(now - last_).count();
    if (elapsed < 2.0 || (drawn_ && since < 5.0)) return;
    last_ = now;
    std::fprintf(stderr, "%s\n", line(done_, total, elapsed).c_str());
    drawn_ = true;
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (mode_ == ProgressMode::none || !drawn_) return;
  std::lock_guard<std::mutex> lock(g_progress_mutex);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // The bar's last state was drawn already; lines end with the final count.
  if (mode_ == ProgressMode::bar)
    std::fprintf(stderr, "\r%s   \n", line(total_, total_, elapsed).c_str());
  else
    std::fprintf(stderr, "%s\n", line(total_, total_, elapsed).c_str());
  std::fflush(stderr);
}

}  // namespace eigenhand::cli
