// Simulation benchmark: cycles per second of the embedded server with 22 agents connected
// in-process that only send (syn) (every cycle: parse, effectors, ODE step, referee, perceptors,
// perceptor text, delivery), against step() alone with the same 22 bodies as the baseline.
// Ends with one line of JSON (DESIGN.md section 5). Run: scripts/bench sim

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/match_server.h"

namespace {

using namespace scorpius;
using namespace std::chrono_literals;

constexpr int kAgents = 22;

// A server with 22 agents in their kick-off positions, handshake done.
struct Match {
  sim::MatchServer server{sim::defaultSimParams(), 1, [] {
                            sim::MatchServerConfig c;
                            c.log = [](const std::string&) {};
                            return c;
                          }()};
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;

  Match() {
    for (int i = 0; i < kAgents; ++i) ports.push_back(server.connectInProcess());
    cycleWith([](int) { return std::string("(scene rsg/agent/sphere.rsg)(syn)"); });
    cycleWith([](int i) {
      return "(init (unum " + std::to_string(i / 2 + 1) + ")(teamname " +
             (i % 2 ? "Reds" : "Blues") + "))(syn)";
    });
    cycleWith([](int i) {
      return "(beam " + std::to_string(-1.0 - (i / 2)) + " " + std::to_string((i / 2) % 5 - 2) +
             " 0)(syn)";
    });
  }
  template <typename F>
  void cycleWith(F message) {
    for (int i = 0; i < kAgents; ++i) (void)ports[static_cast<std::size_t>(i)]->send(message(i));
    server.runCycle();
    drain();
  }
  void drain() {
    for (auto& p : ports) {
      while (true) {
        auto m = p->receive(0ms);
        if (!m.ok() || !m->has_value()) break;
        benchmark::DoNotOptimize(m->value().data());
      }
    }
  }
};

void Gateway22(benchmark::State& state) {
  Match m;
  for (auto _ : state) m.cycleWith([](int) { return std::string("(syn)"); });
  state.SetItemsProcessed(state.iterations());
  state.counters["agents"] = static_cast<double>(m.server.connectedAgents());
}

void StepOnly22(benchmark::State& state) {
  Match m;  // same bodies, then step() directly: no messages, no text
  sim::SimState s = m.server.state();
  const sim::SimParams& p = m.server.params();
  for (auto _ : state) {
    auto ev = sim::step(p, s, {});
    benchmark::DoNotOptimize(ev.percepts.data());
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(Gateway22)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(StepOnly22)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      itemsPerSecond[r.run_name.function_name] = r.counters.at("items_per_second");
  }
  std::map<std::string, double> itemsPerSecond;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double gateway = reporter.itemsPerSecond["Gateway22"];
  const double stepOnly = reporter.itemsPerSecond["StepOnly22"];
  const double matchSeconds = gateway > 0 ? 30000.0 / gateway : 0.0;  // 600 s = 30000 cycles
  std::printf(
      "22 agents: %.0f cycles/s through the gateway, %.0f cycles/s step() only; "
      "a 600 s match takes %.2f s\n",
      gateway, stepOnly, matchSeconds);
  std::printf(
      "{\"benchmark\":\"sim\",\"agents\":22,\"cycles_per_s\":%.0f,"
      "\"baseline_step_only_cycles_per_s\":%.0f,\"match_600s_seconds\":%.3f,"
      "\"target_cycles_per_s\":20000}\n",
      gateway, stepOnly, matchSeconds);
  benchmark::Shutdown();
  return 0;
}
