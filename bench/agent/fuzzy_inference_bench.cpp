// Per-call cost of fuzzy inference: fuzzylite (the baseline) against the lookup surface
// sampled from the same .fll, for the three rule bases in assets/fuzzy/. Prints the speed-up
// and the surfaces' largest error on seeded random points, then ONE line of JSON.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "agent/fuzzy/pass_type_engine.h"
#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"

namespace {

using namespace scorpius::agent;  // NOLINT: benchmark translation unit, not a header

std::string asset(const char* rel) {
  return std::string(SCORPIUS_ASSET_DIR) + "/" + rel;
}

template <typename T>
T loadOrDie(scorpius::Result<T> r) {
  if (!r) {
    std::fprintf(stderr, "bench_agent: %s\n", r.error().message.c_str());
    std::exit(2);
  }
  return std::move(r).value();
}

// Seeded inputs cycled through by every benchmark, so both paths see the same points.
struct Points {
  std::vector<double> ballX, freeDist;
};
Points makePoints() {
  std::mt19937 rng(20260501U);
  Points p;
  for (int i = 0; i < 1024; ++i) {
    p.ballX.push_back(-15.0 + 30.0 * std::generate_canonical<double, 53>(rng));
    p.freeDist.push_back(6.0 * std::generate_canonical<double, 53>(rng));
  }
  return p;
}

struct Engines {
  PassTypeEngine pass;
  StrategyEngine strategy;
  PositioningEngine positioning;
  Points points;
};

template <typename F>
void loop(benchmark::State& state, const Points& pts, F&& f) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(pts.ballX[i], pts.freeDist[i]));
    i = (i + 1) & 1023U;
  }
}

void registerAll(Engines& e) {
  auto reg = [](const char* name, auto fn) {
    benchmark::RegisterBenchmark(name, fn)->Unit(benchmark::kNanosecond);
  };
  reg("pass_type/fuzzylite", [&e](benchmark::State& s) {
    loop(s, e.points, [&](double x, double r) { return e.pass.infer({x, r}).passTypeValue; });
  });
  reg("pass_type/surface", [&e](benchmark::State& s) {
    loop(s, e.points, [&](double x, double r) { return e.pass.lookup({x, r}).passTypeValue; });
  });
  reg("strategy/fuzzylite", [&e](benchmark::State& s) {
    loop(s, e.points,
         [&](double x, double) { return e.strategy.infer(x, BallOwnership::Ours).value; });
  });
  reg("strategy/surface", [&e](benchmark::State& s) {
    loop(s, e.points,
         [&](double x, double) { return e.strategy.lookup(x, BallOwnership::Ours).value; });
  });
  reg("positioning/fuzzylite", [&e](benchmark::State& s) {
    loop(s, e.points, [&](double x, double) { return e.positioning.infer(x).byRole_m[2]; });
  });
  reg("positioning/surface", [&e](benchmark::State& s) {
    loop(s, e.points, [&](double x, double) { return e.positioning.lookup(x).byRole_m[2]; });
  });
}

// Keeps the console output and remembers each benchmark's CPU time per call.
class Recorder : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    // CPU time: the machine is shared, and wall time counts the waits for a core.
    for (const Run& r : runs) ns[r.benchmark_name()] = r.GetAdjustedCPUTime();
  }
  std::map<std::string, double> ns;
};

// Largest |surface - fuzzylite| of the crisp outputs over 4000 seeded points.
double maxError(Engines& e, const std::string& which) {
  std::mt19937 rng(99U);
  double worst = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double x = -15.0 + 30.0 * std::generate_canonical<double, 53>(rng);
    const double r = 6.0 * std::generate_canonical<double, 53>(rng);
    double d = 0.0;
    if (which == "pass_type") {
      const PassTypeDecision a = e.pass.infer({x, r}), b = e.pass.lookup({x, r});
      d = std::max(std::abs(a.passTypeValue - b.passTypeValue),
                   std::abs(a.maxAllowedPassError_m - b.maxAllowedPassError_m));
    } else if (which == "strategy") {
      d = std::abs(e.strategy.infer(x, BallOwnership::Unknown).value -
                   e.strategy.lookup(x, BallOwnership::Unknown).value);
    } else {
      const PositioningDistances a = e.positioning.infer(x), b = e.positioning.lookup(x);
      for (std::size_t k = 0; k < 4; ++k) d = std::max(d, std::abs(a.byRole_m[k] - b.byRole_m[k]));
    }
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  Engines e{loadOrDie(PassTypeEngine::load(asset("fuzzy/pass_type.fll"))),
            loadOrDie(StrategyEngine::load(asset("fuzzy/strategy.fll"))),
            loadOrDie(PositioningEngine::load(asset("fuzzy/positioning.fll"))), makePoints()};
  registerAll(e);
  benchmark::Initialize(&argc, argv);
  Recorder rec;
  benchmark::RunSpecifiedBenchmarks(&rec);
  benchmark::Shutdown();

  std::string json = "{\"bench\":\"agent\",\"unit\":\"cpu_ns_per_call\",\"fuzzy\":{";
  bool first = true;
  for (const char* name : {"pass_type", "strategy", "positioning"}) {
    const std::string n(name);
    if (!rec.ns.count(n + "/fuzzylite") || !rec.ns.count(n + "/surface")) continue;
    const double slow = rec.ns[n + "/fuzzylite"], fast = rec.ns[n + "/surface"];
    const double err = maxError(e, n);
    std::printf("%-12s fuzzylite %9.1f ns  surface %6.1f ns  ratio %6.1fx  max |error| %.4f\n",
                name, slow, fast, slow / fast, err);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s\"%s\":{\"fuzzylite_ns\":%.1f,\"surface_ns\":%.2f,\"ratio\":%.1f,"
                  "\"max_abs_error\":%.5f}",
                  first ? "" : ",", name, slow, fast, slow / fast, err);
    json += buf;
    first = false;
  }
  json += "}}";
  std::printf("%s\n", json.c_str());
  return 0;
}
