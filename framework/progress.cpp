#include "framework/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace rockdem {

namespace {
std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  char buf[32];
  int t = int(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%02d:%02d", t / 60, t % 60);
  return buf;
}
}  // namespace

Progress::Progress(bool enabled) : enabled_(enabled), tty_(isatty(2) != 0) {}

void Progress::begin_phase(const std::string& name) {
  phase_ = name;
  start_ = last_ = std::chrono::steady_clock::now();
  if (enabled_ && !tty_) std::fprintf(stderr, "phase %s: started\n", name.c_str());
}

void Progress::update(uint64_t step, double fraction, bool at_most, const std::string& note) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (tty_ ? 0.2 : 10.0)) return;
  last_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double rate = elapsed > 0 ? double(step) / elapsed : 0;
  double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : -1;
  if (tty_) {
    const int width = 28;
    int filled = fraction >= 0 ? int(std::min(1.0, fraction) * width) : 0;
    std::string bar(size_t(filled), '#');
    bar += std::string(size_t(width - filled), fraction >= 0 ? '.' : ' ');
    std::fprintf(stderr, "\r%-14.14s [%s] %5.1f%%  step %10llu  %9.0f steps/s  left %s%s  %s   ", phase_.c_str(),
                 bar.c_str(), fraction >= 0 ? 100 * fraction : 0.0, (unsigned long long)step, rate,
                 at_most ? "at most " : "", clock_text(left).c_str(), note.c_str());
  } else {
    std::fprintf(stderr, "phase %s: step %llu, %.0f steps/s, %s, left %s%s%s%s\n", phase_.c_str(),
                 (unsigned long long)step, rate,
                 fraction >= 0 ? (std::to_string(int(100 * fraction)) + "%").c_str() : "open-ended",
                 at_most ? "at most " : "", clock_text(left).c_str(), note.empty() ? "" : ", ", note.c_str());
  }
}

void Progress::end_phase(uint64_t step, const std::string& reason) {
  if (!enabled_) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\r%160s\r", "");
  std::fprintf(stderr, "phase %s: %llu steps in %s (%s)\n", phase_.c_str(), (unsigned long long)step,
               clock_text(elapsed).c_str(), reason.c_str());
}

}  // namespace rockdem
