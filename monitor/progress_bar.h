#pragma once
// A one-line progress bar with ETA for long runs, drawn only when stderr is a terminal (so logs
// and CI output stay clean). Wall-clock time is used here only for the ETA, never in a match.

#include <chrono>
#include <iosfwd>
#include <string>

namespace scorpius::cli {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, bool enabled);
  // done/total in any unit; `status` is shown after the bar (e.g. the score).
  void update(double done, double total, const std::string& status);
  void finish();

 private:
  std::ostream& out_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
  bool drawn_ = false;
};

bool stderrIsTerminal();

}  // namespace scorpius::cli
