#pragma once
// How a rendering command tells the user what happened, and which exit code that is.

#include <iosfwd>
#include <string_view>

#include "monitor/render_loop.h"

namespace scorpius::cli {

// Prints the one-line summary (frames, messages, warnings, last state) and returns the exit
// code: 0 when the source ended cleanly, 1 when it ended on an error or no frame was written.
int reportRun(std::string_view command, const Result<RunSummary>& run, const std::string& outDir,
              std::ostream& out, std::ostream& err);

}  // namespace scorpius::cli
