#include "app/cli/progress.hpp"

#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace pdk::cli {

namespace {

std::string duration(double s) {
  char buffer[32];
  if (s < 60)
    std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(buffer, sizeof buffer, "%d min %02d s", int(s) / 60, int(s) % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%d h %02d min", int(s) / 3600, int(s) % 3600 / 60);
  return buffer;
}

}  // namespace

Progress::Progress(std::string what, std::size_t total, bool enabled)
    : what_(std::move(what)),
      total_(total),
      enabled_(enabled && total > 0),
      tty_(::isatty(STDERR_FILENO) == 1) {
  if (enabled_ && tty_) std::cerr << line(0) << std::flush;
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::line(std::size_t done) const {
  const double t = elapsed();
  std::string text = std::to_string(done) + "/" + std::to_string(total_) + " " + what_ + ", " +
                     duration(t) + " elapsed";
  if (done > 0 && done < total_) text += ", ETA " + duration(t / done * (total_ - done));
  if (!tty_) return "pdk: " + text;
  constexpr std::size_t width = 30;
  const std::size_t filled = width * done / total_;
  return "\r[" + std::string(filled, '#') + std::string(width - filled, ' ') + "] " + text +
         "\033[K";
}

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  if (tty_) {
    std::cerr << line(done) << std::flush;
    return;
  }
  const int decile = static_cast<int>(10 * done / total_);
  if (decile == lastDecile_) return;
  lastDecile_ = decile;
  if (done > 0) std::cerr << line(done) << " (" << 10 * decile << " %)\n";
}

void Progress::finish() {
  if (enabled_ && tty_) std::cerr << "\n";
}

}  // namespace pdk::cli
