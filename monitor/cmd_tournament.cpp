// `scorpius tournament`: N seeded embedded matches (no rendering) in J child processes, sides
// swapped for even seeds, written as matches.json / matches.csv / summary.json in --out.
// `scorpius tournament-merge`: the same three files from several runs' matches.json, identical
// to one run over the union of their seeds (for GNU parallel or Slurm job arrays).
// `scorpius tournament-report`: rewrites the generated blocks of docs/results.md from runs.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "monitor/commands.h"
#include "monitor/progress_bar.h"
#include "monitor/render_cli_options.h"
#include "monitor/sim_setup.h"
#include "monitor/team_spec.h"
#include "monitor/tournament_play.h"
#include "monitor/tournament_processes.h"
#include "monitor/tournament_report.h"
#include "monitor/tournament_summary.h"
#include "render/png_writer.h"

namespace scorpius::cli {
namespace {

struct TournamentArgs {
  int matches = 0;
  std::string seeds;
  std::string left = "scorpius";
  std::string right = "baseline";
  double seconds = 600.0;
  int jobs = 0;
  std::string out;
  std::string profile;
  std::string assetDir;
};

Status writeText(const std::filesystem::path& path, const std::string& text) {
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  return render::writeFileAtomically(path.string(), bytes);
}

// All three files or (on the first failure) an error; each file is written atomically.
Status writeResults(const TournamentResults& results, const std::string& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return Error{out + ": " + ec.message()};
  const std::filesystem::path dir(out);
  if (Status s = writeText(dir / "matches.json", resultsJson(results)); !s) return s;
  if (Status s = writeText(dir / "matches.csv", resultsCsv(results)); !s) return s;
  return writeText(dir / "summary.json", summaryJson(results));
}

Result<TournamentPlan> planFor(const TournamentArgs& args) {
  TournamentPlan plan;
  plan.setup = {args.left, args.right, args.seconds};
  if (args.seeds.empty()) {
    if (args.matches <= 0) return Error{"give --matches N or --seeds A..B"};
    for (int i = 1; i <= args.matches; ++i) plan.seeds.push_back(static_cast<std::uint64_t>(i));
  } else {
    auto seeds = parseSeedList(args.seeds);
    if (!seeds) return seeds.error();
    plan.seeds = std::move(seeds).value();
    if (args.matches > 0 && static_cast<std::size_t>(args.matches) != plan.seeds.size()) {
      return Error{"--matches " + std::to_string(args.matches) + " but --seeds lists " +
                   std::to_string(plan.seeds.size())};
    }
  }
  auto params = simParamsFor(args.profile);
  if (!params) return params.error();
  plan.params = std::move(params).value();
  plan.setup.profile = plan.params.profile.name;
  plan.serverProfile = args.profile;
  plan.assetDir = args.assetDir.empty() ? defaultAssetDir() : args.assetDir;
  // Check both specs now, so a typo fails before any match runs.
  if (auto a = parseTeamSpec(args.left, plan.assetDir); !a) {
    return Error{"--left: " + a.error().message};
  }
  if (auto b = parseTeamSpec(args.right, plan.assetDir); !b) {
    return Error{"--right: " + b.error().message};
  }
  return plan;
}

int runTournament(const TournamentArgs& args) {
  auto plan = planFor(args);
  if (!plan) {
    std::cerr << "scorpius tournament: " << plan.error().message << "\n";
    return 2;
  }
  ProgressBar bar(std::cerr, stderrIsTerminal());
  const auto progress = [&bar, n = plan->seeds.size()](double played, int finished, double total) {
    bar.update(played, total, std::to_string(finished) + "/" + std::to_string(n) + " matches");
  };
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const int jobs =
      std::min<int>(args.jobs > 0 ? args.jobs : cores, static_cast<int>(plan->seeds.size()));
  Result<TournamentResults> results = Error{""};
  if (jobs <= 1) {
    results = playTournament(*plan, progress);
  } else {
    ChildRun run;
    run.exe = std::filesystem::read_symlink("/proc/self/exe").string();
    if (!args.profile.empty())
      run.extraArgs.insert(run.extraArgs.end(), {"--profile", args.profile});
    run.extraArgs.insert(run.extraArgs.end(), {"--assets", plan->assetDir});
    run.workDir = (std::filesystem::path(args.out) / ".matches").string();
    run.jobs = jobs;
    std::filesystem::create_directories(run.workDir);
    const double total = plan->setup.seconds * static_cast<double>(plan->seeds.size());
    results = playInChildProcesses(run, plan->setup, plan->seeds, [&](int done, int n) {
      bar.update(done * plan->setup.seconds, total,
                 std::to_string(done) + "/" + std::to_string(n) + " matches");
    });
    if (results) std::filesystem::remove_all(run.workDir);
  }
  bar.finish();
  if (!results) {
    std::cerr << "scorpius tournament: " << results.error().message << "\n";
    return 1;
  }
  printSummary(*results, std::cout);
  if (Status s = writeResults(*results, args.out); !s) {
    std::cerr << "scorpius tournament: " << s.error().message << "\n";
    return 1;
  }
  return 0;
}

int runMerge(const std::vector<std::string>& files, const std::string& out) {
  std::vector<TournamentResults> parts;
  for (const std::string& f : files) {
    auto part = readResultsFile(f);
    if (!part) {
      std::cerr << "scorpius tournament-merge: " << part.error().message << "\n";
      return 1;
    }
    parts.push_back(std::move(part).value());
  }
  auto merged = mergeResults(parts);
  if (!merged) {
    std::cerr << "scorpius " << merged.error().message << "\n";
    return 1;
  }
  printSummary(*merged, std::cout);
  if (Status s = writeResults(*merged, out); !s) {
    std::cerr << "scorpius tournament-merge: " << s.error().message << "\n";
    return 1;
  }
  return 0;
}

int printGoalMatch(const std::string& dir) {
  auto run = readResultsFile(std::filesystem::path(dir) / "matches.json");
  auto args = run ? goalMatchArgs(*run) : Result<std::string>(run.error());
  if (!args) {
    std::cerr << "scorpius tournament-report: " << args.error().message << "\n";
    return 1;
  }
  std::cout << *args << "\n";
  return 0;
}

int runReport(const std::vector<std::string>& dirs, const std::string& docPath, bool goalMatch) {
  if (goalMatch) return printGoalMatch(dirs.front());
  std::vector<TournamentResults> runs;
  for (const std::string& d : dirs) {
    auto run = readResultsFile(std::filesystem::path(d) / "matches.json");
    if (!run) {
      std::cerr << "scorpius tournament-report: " << run.error().message << "\n";
      return 1;
    }
    runs.push_back(std::move(run).value());
  }
  std::ifstream in(docPath, std::ios::binary);
  if (!in) {
    std::cerr << "scorpius tournament-report: " << docPath << ": cannot open\n";
    return 1;
  }
  std::ostringstream doc;
  doc << in.rdbuf();
  auto filled = fillResultsDoc(doc.str(), runs);
  if (!filled) {
    std::cerr << "scorpius " << docPath << ": " << filled.error().message << "\n";
    return 1;
  }
  if (Status s = writeText(docPath, *filled); !s) {
    std::cerr << "scorpius tournament-report: " << s.error().message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void addTournamentCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<TournamentArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tournament",
      "Play N seeded embedded matches in parallel and summarise them with statistics");
  cmd->add_option("--matches,-n", args->matches, "Matches to play (seeds 1..N)");
  cmd->add_option("--seeds", args->seeds,
                  "Seeds to play instead: A..B, a list 3,5,9 or both (1..50,60); even seeds swap "
                  "sides, so split runs merge to one");
  cmd->add_option("--left", args->left,
                  "Team A (reported as 'for'): scorpius | baseline, parts off: "
                  "scorpius:-strategy,-passtype,-dribble,-marking,-say")
      ->capture_default_str();
  cmd->add_option("--right", args->right, "Team B (reported as 'against')")->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "Game seconds per match (600 = two halves)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--jobs,-j", args->jobs, "Matches at once (default: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out,-o", args->out, "Folder for matches.json, matches.csv, summary.json")
      ->required();
  cmd->add_option("--profile", args->profile,
                  "Server profile JSON for the server and both teams' bodies, e.g. "
                  "assets/profiles/embedded-paper-keeper.json (default: embedded)");
  cmd->add_option("--assets", args->assetDir, "Asset folder (default: the built-in one)");
  cmd->callback([args, &exit] { exit.value = runTournament(*args); });
}

void addTournamentMergeCommand(CLI::App& app, ExitCode& exit) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "tournament-merge", "Combine tournament runs (matches.json or their folders) into one");
  cmd->add_option("files", *files, "matches.json files or tournament --out folders")->required();
  cmd->add_option("--out,-o", *out, "Folder for the merged matches.json, matches.csv, summary.json")
      ->required();
  cmd->callback([files, out, &exit] { exit.value = runMerge(*files, *out); });
}

void addTournamentReportCommand(CLI::App& app, ExitCode& exit) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto doc = std::make_shared<std::string>();
  auto goalMatch = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "tournament-report", "Rewrite the generated tables of a results doc from tournament runs");
  cmd->add_option("runs", *dirs,
                  "tournament --out folders: the main run, ablations, keeper, sweep "
                  "(embedded-margin-M) and goal-rate runs; each block reads its own profile, "
                  "and of two runs of the same teams the one from the lower seed")
      ->required();
  auto* docOption =
      cmd->add_option("--doc", *doc, "Markdown file with <!-- results:NAME --> blocks");
  cmd->add_flag("--goal-match", *goalMatch,
                "Print `scorpius snapshot` options for the first run's first goal instead")
      ->excludes(docOption);
  cmd->callback([dirs, doc, goalMatch, &exit] {
    if (!*goalMatch && doc->empty()) {
      std::cerr << "scorpius tournament-report: --doc FILE or --goal-match is required\n";
      exit.value = 2;
      return;
    }
    exit.value = runReport(*dirs, *doc, *goalMatch);
  });
}

}  // namespace scorpius::cli
