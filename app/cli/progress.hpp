#pragma once
// A progress report on stderr for long sub-commands: a redrawn bar on a terminal, otherwise
// (logs, CI) one line per 10 %.

#include <chrono>
#include <cstddef>
#include <string>

namespace pdk::cli {

/// Reports `done / total` with elapsed time and an estimate of the time left.
class Progress {
 public:
  /// `what` names the items ("frames"); nothing is printed when `enabled` is false.
  Progress(std::string what, std::size_t total, bool enabled);
  /// Records that `done` items are finished and redraws.
  void update(std::size_t done);
  /// Ends the bar's line on a terminal.
  void finish();
  /// Seconds since construction.
  double elapsed() const;

 private:
  std::string line(std::size_t done) const;

  std::string what_;
  std::size_t total_;
  bool enabled_;
  bool tty_;
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace pdk::cli
