// Terminal progress line.
#include "core/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace vibcon {

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0)) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh %02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm %02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

Progress::Progress(double total, std::string label, bool quiet)
    : total_(total),
      label_(std::move(label)),
      enabled_(!quiet && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

Progress::~Progress() { finish(); }

void Progress::update(double done, const std::string& detail) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0.0 ? std::min(done / total_, 1.0) : 1.0;
  const double eta = frac > 0.0 ? elapsed * (1.0 - frac) / frac : -1.0;
  constexpr int width = 30;
  const int filled = static_cast<int>(frac * width);
  std::string bar(filled, '#');
  bar.resize(width, ' ');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  elapsed %s  ETA %s  %s\033[K", label_.c_str(),
               bar.c_str(), 100.0 * frac, format_duration(elapsed).c_str(),
               format_duration(eta).c_str(), detail.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  std::fprintf(stderr, "\n");
}

}  // namespace vibcon
