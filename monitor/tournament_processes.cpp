#include "monitor/tournament_processes.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>

extern char** environ;

namespace scorpius::cli {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

Result<pid_t> spawnSeed(const ChildRun& run, const TournamentSetup& setup, std::uint64_t seed,
                        const std::filesystem::path& dir) {
  std::vector<std::string> args = {run.exe,  "tournament", "--seeds",   std::to_string(seed),
                                   "--jobs", "1",          "--seconds", number(setup.seconds),
                                   "--left", setup.teamA,  "--right",   setup.teamB,
                                   "--out",  dir.string()};
  args.insert(args.end(), run.extraArgs.begin(), run.extraArgs.end());
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = dir.string() + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, run.exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    return Error{run.exe + ": cannot start a match process for seed " + std::to_string(seed)};
  return pid;
}

}  // namespace

Result<TournamentResults> playInChildProcesses(const ChildRun& run, const TournamentSetup& setup,
                                               const std::vector<std::uint64_t>& seeds,
                                               const std::function<void(int, int)>& finished) {
  std::map<pid_t, std::uint64_t> running;
  std::size_t next = 0;
  int done = 0;
  std::string failure;
  auto dirOf = [&](std::uint64_t seed) {
    return std::filesystem::path(run.workDir) / ("seed-" + std::to_string(seed));
  };
  while (next < seeds.size() || !running.empty()) {
    while (failure.empty() && next < seeds.size() && static_cast<int>(running.size()) < run.jobs) {
      auto pid = spawnSeed(run, setup, seeds[next], dirOf(seeds[next]));
      if (!pid) {
        failure = pid.error().message;
        break;
      }
      running[*pid] = seeds[next++];
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0 || running.count(pid) == 0) continue;
    const std::uint64_t seed = running[pid];
    running.erase(pid);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      if (failure.empty()) {
        failure = "seed " + std::to_string(seed) + " failed, see " + dirOf(seed).string() + ".log";
      }
    }
    if (finished) finished(++done, static_cast<int>(seeds.size()));
  }
  if (!failure.empty()) return Error{failure};
  std::vector<TournamentResults> parts;
  for (std::uint64_t seed : seeds) {
    auto part = readResultsFile(dirOf(seed) / "matches.json");
    if (!part) return part.error();
    parts.push_back(std::move(part).value());
  }
  return mergeResults(parts);
}

}  // namespace scorpius::cli
