// bench_match: a full seeded embedded match, scorpius against baseline, 22 agents, nothing
// rendered: the code path of `scorpius match --no-render` (EmbeddedMatch). In the same run:
//   * the split: the same match composed from its parts (two Teams, one MatchServer, as
//     EmbeddedMatch::step does) with each part timed, to show agents against server;
//   * the baseline: the server alone stepping the same number of cycles with 22 in-process
//     agents that only send (syn) (what `scripts/bench sim` measures).
// Prints wall and CPU seconds, cycles/s and times real time, then one line of JSON (DESIGN.md
// section 5). Options: --seconds S (game time, default 600), --seed N (default 1), --no-split.

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "agent/team/team.h"
#include "monitor/embedded_match.h"
#include "monitor/match_report.h"
#include "monitor/sim_setup.h"
#include "monitor/team_spec.h"
#include "sim/match_server.h"

namespace {

using namespace scorpius;
using namespace std::chrono_literals;

struct Options {
  double seconds = 600.0;
  std::uint64_t seed = 1;
  bool split = true;
};

bool parseOptions(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--seconds" && hasValue) {
      o.seconds = std::strtod(argv[++i], nullptr);
    } else if (a == "--seed" && hasValue) {
      o.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--no-split") {
      o.split = false;
    } else {
      std::fprintf(stderr,
                   "bench_match: unknown argument '%s' (--seconds S, --seed N, --no-split)\n",
                   a.c_str());
      return false;
    }
  }
  if (o.seconds > 0.0) return true;
  std::fprintf(stderr, "bench_match: --seconds must be positive\n");
  return false;
}

// Wall and process CPU time since construction, in seconds.
class Stopwatch {
 public:
  Stopwatch() : wall0_(std::chrono::steady_clock::now()), cpu0_(cpuNow()) {}
  [[nodiscard]] double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  [[nodiscard]] double cpu() const { return cpuNow() - cpu0_; }
  static double cpuNow() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }

 private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_;
};

// FNV-1a of the result JSON: equal hashes = the same match (score, kicks, passes, shares).
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "bench_match: %s\n", what.c_str());
  std::exit(1);
}

cli::MatchConfig matchConfig(const Options& o) {
  cli::MatchConfig c;
  auto params = cli::simParamsFor("");
  if (!params) fail(params.error().message);
  c.params = std::move(params).value();
  c.seed = o.seed;
  c.seconds = o.seconds;
  auto left = cli::parseTeamSpec("scorpius", SCORPIUS_ASSET_DIR);
  auto right = cli::parseTeamSpec("baseline", SCORPIUS_ASSET_DIR);
  if (!left || !right) fail("team spec: " + (left ? right.error() : left.error()).message);
  c.left = std::move(left).value();
  c.right = std::move(right).value();
  // As `scorpius match --no-render` without --traces: nothing reads the traces' ball paths.
  c.left.ballPathsInTraces = c.right.ballPathsInTraces = false;
  return c;
}

struct FullRun {
  double setupWall = 0, playWall = 0, playCpu = 0;
  std::uint32_t cycles = 0;
  int scoreLeft = 0, scoreRight = 0;
  std::uint64_t resultHash = 0;
  std::uint64_t stateHash = 0;  // sim::stateHash of the final state, bit for bit
};

// The headline: EmbeddedMatch exactly as `scorpius match --no-render` plays it.
FullRun runEmbedded(const Options& o) {
  FullRun r;
  const cli::MatchConfig config = matchConfig(o);
  const Stopwatch setup;
  auto match = cli::EmbeddedMatch::create(config);
  if (!match) fail(match.error().message);
  r.setupWall = setup.wall();
  const std::uint32_t cycle0 = (*match)->state().cycle;
  const Stopwatch play;
  while (!(*match)->finished()) {
    if (Status s = (*match)->step(); !s) fail(s.error().message);
  }
  r.playWall = play.wall();
  r.playCpu = play.cpu();
  r.cycles = (*match)->state().cycle - cycle0;
  r.scoreLeft = (*match)->state().referee.scoreLeft;
  r.scoreRight = (*match)->state().referee.scoreRight;
  r.resultHash = fnv1a(cli::matchResultJson(**match, o.seed));
  r.stateHash = sim::stateHash((*match)->state());
  return r;
}

struct SplitRun {
  double agents = 0, server = 0;        // wall seconds in Team::step (both teams) and runCycle
  double agentsCpu = 0, serverCpu = 0;  // the same in CPU seconds: the figures under load
  int scoreLeft = 0, scoreRight = 0;
};

std::vector<std::unique_ptr<protocol::AgentPort>> elevenPorts(sim::MatchServer& server) {
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;
  ports.reserve(11);
  for (int i = 0; i < 11; ++i) ports.push_back(server.connectInProcess());
  return ports;
}

// The same match from its parts (EmbeddedMatch::step without stats), each part timed.
SplitRun runSplit(const Options& o) {
  const cli::MatchConfig c = matchConfig(o);
  sim::MatchServer server(c.params, c.seed);
  agent::TeamConfig lc = c.left, rc = c.right;
  lc.hint = Side::Left;
  rc.hint = Side::Right;
  agent::TeamEngineCache engines;  // as EmbeddedMatch::create: one load for both teams
  auto le = engines.forDir(lc.assetDir);
  if (!le) fail("left team: " + le.error().message);
  auto left = agent::Team::create(lc, elevenPorts(server), *le.value());
  if (!left) fail("left team: " + left.error().message);
  auto re = engines.forDir(rc.assetDir);
  if (!re) fail("right team: " + re.error().message);
  auto right = agent::Team::create(rc, elevenPorts(server), *re.value());
  if (!right) fail("right team: " + right.error().message);
  SplitRun r;
  auto finished = [&] {
    return server.state().referee.playMode == PlayMode::GameOver ||
           sim::gameTime_s(server.params(), server.state()) >= o.seconds;
  };
  while (!finished()) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = Stopwatch::cpuNow();
    if (Status s = (*left)->step(); !s) fail(s.error().message);
    if (Status s = (*right)->step(); !s) fail(s.error().message);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = Stopwatch::cpuNow();
    server.runCycle();
    const auto t2 = std::chrono::steady_clock::now();
    const double c2 = Stopwatch::cpuNow();
    r.agents += std::chrono::duration<double>(t1 - t0).count();
    r.server += std::chrono::duration<double>(t2 - t1).count();
    r.agentsCpu += c1 - c0;
    r.serverCpu += c2 - c1;
  }
  r.scoreLeft = server.state().referee.scoreLeft;
  r.scoreRight = server.state().referee.scoreRight;
  return r;
}

struct Timing {
  double wall = 0, cpu = 0;
};

// Baseline: the server alone, 22 agents that only answer (syn), the same number of cycles.
Timing runSilentServer(std::uint32_t cycles, std::uint64_t seed) {
  sim::MatchServerConfig quiet;
  quiet.log = [](const std::string&) {};
  sim::MatchServer server(sim::defaultSimParams(), seed, quiet);
  std::vector<std::unique_ptr<protocol::AgentPort>> ports = elevenPorts(server);
  for (auto& p : elevenPorts(server)) ports.push_back(std::move(p));
  auto cycleWith = [&](auto message) {
    for (std::size_t i = 0; i < ports.size(); ++i) (void)ports[i]->send(message(i));
    server.runCycle();
    for (auto& p : ports) {
      for (auto m = p->receive(0ms); m.ok() && m->has_value(); m = p->receive(0ms)) {
      }
    }
  };
  cycleWith([](std::size_t) { return std::string("(scene rsg/agent/sphere.rsg)(syn)"); });
  cycleWith([](std::size_t i) {
    return "(init (unum " + std::to_string(i / 2 + 1) + ")(teamname " + (i % 2 ? "Reds" : "Blues") +
           "))(syn)";
  });
  cycleWith([](std::size_t i) {
    const std::size_t pair = i / 2;  // both teams' player k stand at the same own-half spot
    return "(beam " + std::to_string(-1.0 - static_cast<double>(pair)) + " " +
           std::to_string(static_cast<int>(pair) % 5 - 2) + " 0)(syn)";
  });
  const Stopwatch w;
  for (std::uint32_t k = 0; k < cycles; ++k) cycleWith([](std::size_t) { return "(syn)"; });
  return {w.wall(), w.cpu()};
}

double loadAverage() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parseOptions(argc, argv, o)) return 2;
  const double loadBefore = loadAverage();
  const FullRun full = runEmbedded(o);
  const double cycleS = sim::defaultSimParams().world.cycle_s;
  const double gameS = full.cycles * cycleS;
  std::printf(
      "match %.0f s server time, seed %llu: %d:%d, result hash %016llx, state hash %016llx\n",
      gameS, static_cast<unsigned long long>(o.seed), full.scoreLeft, full.scoreRight,
      static_cast<unsigned long long>(full.resultHash),
      static_cast<unsigned long long>(full.stateHash));
  std::printf("  setup (assets, 22 players)   %7.3f s wall\n", full.setupWall);
  std::printf(
      "  play %u cycles               %7.3f s wall  %7.3f s CPU  %8.0f cycles/s  %6.1fx real "
      "time\n",
      full.cycles, full.playWall, full.playCpu, full.cycles / full.playWall, gameS / full.playWall);
  SplitRun split;
  if (o.split) {
    split = runSplit(o);
    const double total = split.agents + split.server;
    std::printf(
        "  split (same match from its parts, %d:%d): agents %.3f s (%.0f %%), server %.3f s (%.0f "
        "%%)\n",
        split.scoreLeft, split.scoreRight, split.agents, 100.0 * split.agents / total, split.server,
        100.0 * split.server / total);
    std::printf("  split in CPU time: agents %.3f s, server %.3f s\n", split.agentsCpu,
                split.serverCpu);
    if (split.scoreLeft != full.scoreLeft || split.scoreRight != full.scoreRight) {
      std::printf("  warning: the split match ended with another score than the embedded one\n");
    }
  }
  const Timing quiet = runSilentServer(full.cycles, o.seed);
  const double silent = quiet.wall;
  std::printf(
      "  baseline: server alone, 22 (syn)-only agents, %u cycles: %.3f s wall, %.3f s CPU (%.0f "
      "cycles/s)\n",
      full.cycles, silent, quiet.cpu, full.cycles / silent);
  std::printf("  match / baseline: %.2f; target: a 600 s match in at most 3 s (200x real time)\n",
              full.playWall / silent);
  std::printf(
      "{\"bench\":\"match\",\"seed\":%llu,\"server_time_s\":%.1f,\"cycles\":%u,\"score\":\"%d:%d\","
      "\"result_hash\":\"%016llx\",\"state_hash\":\"%016llx\",\"setup_wall_s\":%.3f,\"wall_s\":%."
      "3f,\"cpu_s\":%.3f,"
      "\"cycles_per_s\":%.0f,\"x_real_time\":%.1f,\"agents_s\":%.3f,\"server_s\":%.3f,"
      "\"agents_cpu_s\":%.3f,\"server_cpu_s\":%.3f,"
      "\"baseline\":\"server alone with 22 syn-only agents\",\"baseline_wall_s\":%.3f,"
      "\"baseline_cpu_s\":%.3f,"
      "\"ratio_to_baseline\":%.2f,\"target_wall_s\":3.0,\"load_average\":%.2f}\n",
      static_cast<unsigned long long>(o.seed), gameS, full.cycles, full.scoreLeft, full.scoreRight,
      static_cast<unsigned long long>(full.resultHash),
      static_cast<unsigned long long>(full.stateHash), full.setupWall, full.playWall, full.playCpu,
      full.cycles / full.playWall, gameS / full.playWall, split.agents, split.server,
      split.agentsCpu, split.serverCpu, silent, quiet.cpu, full.playWall / silent, loadBefore);
  return 0;
}
