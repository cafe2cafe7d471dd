#pragma once
// Parallel tournaments: each seed is played by a child process of this same binary
// (`scorpius tournament --seeds S --jobs 1`), at most `jobs` at once, and the children's
// matches.json are merged. Processes, not threads, because ODE's threading support aborts when
// two worlds step in two threads at once.

#include <functional>
#include <string>
#include <vector>

#include "monitor/tournament_record.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct ChildRun {
  std::string exe;                     // this binary (/proc/self/exe)
  std::vector<std::string> extraArgs;  // --profile / --assets to pass on
  std::string workDir;                 // one folder per seed is made here
  int jobs = 2;
};

// `finished(done, total)` after each child ends. Errors name the seed and its log file.
Result<TournamentResults> playInChildProcesses(const ChildRun& run, const TournamentSetup& setup,
                                               const std::vector<std::uint64_t>& seeds,
                                               const std::function<void(int, int)>& finished);

}  // namespace scorpius::cli
