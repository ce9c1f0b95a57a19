// A progress line with an ETA for long runs: drawn on stderr only when it is a terminal and the
// user did not ask for quiet, so scripts and CI logs stay clean.
#pragma once
#include <chrono>
#include <string>

namespace vibcon {

class Progress {
 public:
  // total: units of work (points, steps, runs); label: what is counted.
  Progress(double total, std::string label, bool quiet);
  ~Progress();
  // Redraws at most ten times a second; `detail` is appended (e.g. "12.3 M steps/s").
  void update(double done, const std::string& detail = "");
  void finish();
  bool enabled() const { return enabled_; }

 private:
  double total_;
  std::string label_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1h 02m", "3m 05s", "12s".
std::string format_duration(double seconds);

}  // namespace vibcon
