#include "monitor/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ostream>

namespace scorpius::cli {

bool stderrIsTerminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

ProgressBar::ProgressBar(std::ostream& out, bool enabled)
    : out_(out), enabled_(enabled), start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

void ProgressBar::update(double done, double total, const std::string& status) {
  if (!enabled_ || total <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(250)) return;
  lastDraw_ = now;
  drawn_ = true;
  const double f = std::clamp(done / total, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(f * kWidth);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = f > 0 ? elapsed * (1.0 - f) / f : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "\r[%-*s] %3.0f%%  ETA %4.0f s  %s", kWidth,
                std::string(static_cast<std::size_t>(filled), '#').c_str(), 100.0 * f, eta,
                status.c_str());
  out_ << line << std::flush;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) out_ << "\n";
}

}  // namespace scorpius::cli
