// bench_decide: decision time per agent per cycle, i.e. the full world-model update (parse the
// perceptor message, update the estimator) plus every phase-1 decision maker (shoot to goal
// with 7 targets, can pass to 10 teammates, can dribble, find opponent to mark). The baseline
// measured in the same run is the world-model update alone. Ends with one JSON line.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "agent/decide/phase1.h"
#include "agent/world/localisation.h"
#include "agent/world/world_estimator.h"
#include "protocol/agent_perceptors.h"

namespace {

using namespace scorpius;
using namespace scorpius::agent;
constexpr double kRad = 180.0 / 3.141592653589793;

protocol::Polar polarTo(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  return {d.norm(), std::atan2(d.y(), d.x()) * kRad, std::atan2(d.z(), d.head<2>().norm()) * kRad};
}

// Cycle i of a synthetic match seen by left #6 at midfield: everything drifts a little.
std::string perceptText(int i) {
  const double t = i * 0.02;
  const Eigen::Vector3d cam(-1.0 + 0.5 * std::sin(t), 0.3 * std::cos(t), 0.22);
  protocol::Percept p;
  p.serverTime_s = 10.0 + t;
  p.gameState = protocol::GameStatePercept{std::nullopt, Side::Unknown, 0, 0, t, PlayMode::PlayOn};
  protocol::Vision v;
  for (const char* n : {"F1R", "F2R", "G1R", "G2R"}) {
    v.landmarks.push_back({n, polarTo(cam, *landmarkPosition(n, FieldGeometry{}))});
  }
  v.ball = polarTo(cam, {0.2 + 0.3 * std::sin(1.3 * t), 0.1, 0.042});
  for (int k = 0; k < 21; ++k) {
    const bool mate = k < 10;
    const double x = (mate ? -12.0 : 12.0) + (k % 10) * 2.2 * (mate ? 1 : -1) + std::sin(t + k);
    const double y = -8.0 + 1.6 * (k % 10) + std::cos(t * 0.7 + k);
    protocol::SeenPlayer sp{mate ? "Scorpius" : "Other",
                            mate ? (k < 5 ? k + 1 : k + 2) : k - 9,
                            {{"", polarTo(cam, {x, y, 0.22})}}};
    if (std::abs(wrapAngle(std::atan2(y - cam.y(), x - cam.x()))) < 1.57) v.players.push_back(sp);
  }
  p.vision = v;
  return protocol::writePercept(p);
}

struct Rig {
  std::vector<std::string> texts;
  AgentParams params;
  Phase1Inputs inputs;
  Rig() {
    for (int i = 0; i < 3000; ++i) texts.push_back(perceptText(i));
    inputs.markArea = {{-8.0, -6.0}, {2.0, 6.0}};
  }
};

const Rig& rig() {
  static const Rig r;
  return r;
}

double oneCycle(WorldEstimator& est, int i, bool decide) {
  const auto& r = rig();
  const auto start = std::chrono::steady_clock::now();
  auto parsed = protocol::parsePercept(r.texts[static_cast<std::size_t>(i) % r.texts.size()]);
  est.update(*parsed);
  if (decide) {
    const Phase1Result res = runPhase1(est.model(), r.inputs, r.params);
    benchmark::DoNotOptimize(res);
  }
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

void BM_WorldModelUpdate(benchmark::State& state) {
  WorldEstimator est(rig().params, "Scorpius", 6);
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(oneCycle(est, i++, false));
}
BENCHMARK(BM_WorldModelUpdate);

void BM_DecidePerAgentCycle(benchmark::State& state) {
  WorldEstimator est(rig().params, "Scorpius", 6);
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(oneCycle(est, i++, true));
}
BENCHMARK(BM_DecidePerAgentCycle);

std::pair<double, double> percentiles(bool decide, int cycles) {
  WorldEstimator est(rig().params, "Scorpius", 6);
  std::vector<double> us;
  for (int i = 0; i < cycles; ++i) us.push_back(oneCycle(est, i, decide));
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us[us.size() * 99 / 100]};
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const int cycles = 20000;
  const auto base = percentiles(false, cycles);
  const auto full = percentiles(true, cycles);
  std::printf(
      "{\"bench\":\"decide\",\"cycles\":%d,\"p50_us\":%.2f,\"p99_us\":%.2f,"
      "\"baseline\":\"world model update alone\",\"baseline_p50_us\":%.2f,"
      "\"baseline_p99_us\":%.2f,\"target_p99_us\":200}\n",
      cycles, full.first, full.second, base.first, base.second);
  return 0;
}
