// bench_decide: decision time per agent per cycle, i.e. the full world-model update (parse the
// perceptor message, update the estimator) plus every phase-1 decision maker (shoot to goal
// with 7 targets, can pass to 10 teammates, can dribble, find opponent to mark). The baseline
// measured in the same run is the world-model update alone. Wall-clock percentiles, and the
// same cycles timed by the thread's CPU clock: on a shared machine the wall-clock tail is
// preemption (a cycle that lost the core), which the CPU clock does not count. Ends with one
// JSON line.

#include <benchmark/benchmark.h>
#include <time.h>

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

double threadCpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

// Wall-clock microseconds of one cycle; cpu_us (when given) gets its thread CPU time.
double oneCycle(WorldEstimator& est, int i, bool decide, double* cpu_us = nullptr) {
  const auto& r = rig();
  const double cpu0 = cpu_us ? threadCpu_us() : 0.0;
  const auto start = std::chrono::steady_clock::now();
  auto parsed = protocol::parsePercept(r.texts[static_cast<std::size_t>(i) % r.texts.size()]);
  est.update(*parsed);
  if (decide) {
    const Phase1Result res = runPhase1(est.model(), r.inputs, r.params);
    benchmark::DoNotOptimize(res);
  }
  const double wall =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  if (cpu_us) *cpu_us = threadCpu_us() - cpu0;
  return wall;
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

struct Percentiles {
  double p50 = 0, p99 = 0, cpuP50 = 0, cpuP99 = 0;
};

Percentiles percentiles(bool decide, int cycles) {
  WorldEstimator est(rig().params, "Scorpius", 6);
  std::vector<double> us, cpu;
  for (int i = 0; i < cycles; ++i) {
    double c = 0.0;
    us.push_back(oneCycle(est, i, decide, &c));
    cpu.push_back(c);
  }
  std::sort(us.begin(), us.end());
  std::sort(cpu.begin(), cpu.end());
  const std::size_t mid = us.size() / 2, tail = us.size() * 99 / 100;
  return {us[mid], us[tail], cpu[mid], cpu[tail]};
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
      "\"cpu_p50_us\":%.2f,\"cpu_p99_us\":%.2f,"
      "\"baseline\":\"world model update alone\",\"baseline_p50_us\":%.2f,"
      "\"baseline_p99_us\":%.2f,\"target_p99_us\":200}\n",
      cycles, full.p50, full.p99, full.cpuP50, full.cpuP99, base.p50, base.p99);
  return 0;
}
