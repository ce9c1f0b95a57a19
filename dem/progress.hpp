// A one-line progress bar on stderr (simulated time, steps/s, ETA), only when stderr is a
// terminal and the run is not quiet.
#pragma once
#include <chrono>
#include <string>

namespace vibcon::dem {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total_s, bool quiet);
  // Redraws at most a few times per second.
  void update(double sim_time_s, std::uint64_t steps);
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  double total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
  std::uint64_t first_steps_ = 0;
  double first_t_ = 0.0;
  bool started_ = false;
};

}  // namespace vibcon::dem
