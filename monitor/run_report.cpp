#include "monitor/run_report.h"

#include <ostream>

namespace scorpius::cli {

int reportRun(std::string_view command, const Result<RunSummary>& run, const std::string& outDir,
              std::ostream& out, std::ostream& err) {
  if (!run) {
    err << "scorpius " << command << ": " << run.error().message << "\n";
    return 1;
  }
  const RunSummary& s = *run;
  const GameState& g = s.last;
  out << "scorpius " << command << ": " << s.framesWritten << " frames in " << outDir << " from "
      << s.payloads << " messages (" << s.badMessages << " bad, " << s.warnings
      << " warnings); last t=" << g.time_s << " s " << playModeName(g.playMode) << " "
      << (g.teamLeft.empty() ? "left" : g.teamLeft) << " " << g.scoreLeft << ":" << g.scoreRight
      << " " << (g.teamRight.empty() ? "right" : g.teamRight) << "\n";
  if (!s.fatal.empty()) {
    err << "scorpius " << command << ": " << s.fatal << "\n";
    return 1;
  }
  if (s.framesWritten == 0) {
    err << "scorpius " << command << ": no frame matched the selection\n";
    return 1;
  }
  return 0;
}

}  // namespace scorpius::cli
