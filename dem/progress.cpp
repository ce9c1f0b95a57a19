// Terminal progress bar.
#include "dem/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace vibcon::dem {

ProgressBar::ProgressBar(std::string label, double total_s, bool quiet)
    : label_(std::move(label)), total_(total_s), enabled_(!quiet && ::isatty(STDERR_FILENO)) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void ProgressBar::update(double t, std::uint64_t steps) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    first_steps_ = steps;
    first_t_ = t;
    start_ = now;
  }
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0 ? std::clamp(t / total_, 0.0, 1.0) : 0.0;
  const double rate = wall > 0 ? static_cast<double>(steps - first_steps_) / wall : 0.0;
  // ETA from the rate since this process started (a resumed run began part way).
  const double done = t - first_t_, left = total_ - t;
  const double eta = done > 0 && wall > 0 ? wall * std::max(left, 0.0) / done : 0.0;
  const int width = 30, filled = static_cast<int>(frac * width);
  std::string bar(filled, '=');
  bar += std::string(width - filled, ' ');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  t = %.4f / %.4f s  %.0f steps/s  ETA %02d:%02d:%02d ",
               label_.c_str(), bar.c_str(), 100.0 * frac, t, total_, rate,
               static_cast<int>(eta / 3600), static_cast<int>(eta / 60) % 60,
               static_cast<int>(eta) % 60);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && started_) std::fprintf(stderr, "\n");
  started_ = false;
}

}  // namespace vibcon::dem
