// Agent-side percept parsing (protocol/agent_perceptors.h) on the embedded server's own
// messages with 22 players: parsePercept (the streaming path) against parsePerceptGeneral (the
// tree reader it falls back to), in the same run. The messages come from a MatchServer with
// 22 in-process agents standing in their halves, 60 cycles, so a third of them carry (See ...).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "protocol/agent_perceptors.h"
#include "sim/match_server.h"

namespace {

using namespace std::chrono_literals;
using scorpius::protocol::AgentPort;

std::vector<std::string> collectPercepts() {
  scorpius::sim::MatchServerConfig quiet;
  quiet.log = [](const std::string&) {};
  scorpius::sim::MatchServer server(scorpius::sim::defaultSimParams(), 1, quiet);
  std::vector<std::unique_ptr<AgentPort>> ports;
  ports.reserve(22);
  for (int i = 0; i < 22; ++i) ports.push_back(server.connectInProcess());
  std::vector<std::string> out;
  auto cycle = [&](int k) {
    for (std::size_t i = 0; i < ports.size(); ++i) {
      const std::size_t pair = i / 2;  // both teams' players of one number
      const std::string unum = std::to_string(pair + 1);
      const std::string first =
          k == 0   ? "(scene rsg/agent/sphere.rsg)"
          : k == 1 ? "(init (unum " + unum + ")(teamname " + (i % 2 ? "Reds" : "Blues") + "))"
          : k == 2 ? "(beam " + std::to_string(-1.0 - static_cast<double>(pair)) + " " +
                         std::to_string(static_cast<int>(pair) % 5 - 2) + " 0)"
                   : "";
      (void)ports[i]->send(first + "(syn)");
    }
    server.runCycle();
    for (auto& p : ports) {
      for (auto m = p->receive(0ms); m.ok() && m->has_value(); m = p->receive(0ms)) {
        if (k > 2) out.push_back(std::move(**m));
      }
    }
  };
  for (int k = 0; k < 63; ++k) cycle(k);
  return out;
}

const std::vector<std::string>& percepts() {
  static const std::vector<std::string> messages = collectPercepts();
  return messages;
}

template <typename Parse>
void parseAll(benchmark::State& state, Parse parse) {
  std::size_t bytes = 0;
  for (const auto& m : percepts()) bytes += m.size();
  for (auto _ : state) {
    for (const auto& m : percepts()) {
      auto p = parse(m);
      if (!p) state.SkipWithError(p.error().message.c_str());
      benchmark::DoNotOptimize(p);
    }
  }
  const auto passes = static_cast<std::int64_t>(state.iterations());
  state.SetBytesProcessed(passes * static_cast<std::int64_t>(bytes));
  state.SetItemsProcessed(passes * static_cast<std::int64_t>(percepts().size()));
}

void PerceptStream(benchmark::State& state) {
  parseAll(state, [](const std::string& m) { return scorpius::protocol::parsePercept(m); });
}
void PerceptGeneral(benchmark::State& state) {
  parseAll(state, [](const std::string& m) { return scorpius::protocol::parsePerceptGeneral(m); });
}

BENCHMARK(PerceptStream)->Unit(benchmark::kMicrosecond)->MinTime(0.3)->Repetitions(3);
BENCHMARK(PerceptGeneral)->Unit(benchmark::kMicrosecond)->MinTime(0.3)->Repetitions(3);

}  // namespace
