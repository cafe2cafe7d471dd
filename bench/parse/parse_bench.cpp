// Parse throughput of a 22-robot monitor stream on one core: bytes decoded into Frames,
// beside a raw byte scan (counting parentheses) of the same bytes in the same run; and the
// agents' percept reader (percept_bench.cpp). Ends with one line of JSON per part (DESIGN.md
// section 5). Run: scripts/bench parse
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "protocol/monitor_decoder.h"
#include "stream_synth.h"

namespace {

using scorpius::Frame;
using scorpius::bench::SynthStream;
using scorpius::protocol::MonitorDecoder;

const SynthStream& stream() {
  static const SynthStream s = [] {
    auto r = scorpius::bench::makeTwentyTwoRobotStream(SCORPIUS_FIXTURE_DIR, 8);
    if (!r) {
      std::fprintf(stderr, "bench_parse: %s\n", r.error().message.c_str());
      std::exit(1);
    }
    return std::move(*r);
  }();
  return s;
}

void setCounters(benchmark::State& state) {
  const auto passes = static_cast<std::int64_t>(state.iterations());
  state.SetBytesProcessed(passes * static_cast<std::int64_t>(stream().bytes));
  state.SetItemsProcessed(passes * static_cast<std::int64_t>(stream().messages.size()));
}

// The floor: one pass over the bytes doing the least a parser must (find the parentheses).
void RawScan(benchmark::State& state) {
  for (auto _ : state) {
    std::size_t depth = 0;
    for (const std::string& m : stream().messages) {
      for (char c : m) depth += (c == '(') + (c == ')');
    }
    benchmark::DoNotOptimize(depth);
  }
  setCounters(state);
}

// Decode every message and extract a Frame (ball, players, every body part's world pose).
void DecodeToFrames(benchmark::State& state) {
  MonitorDecoder decoder;
  Frame frame;
  std::size_t players = 0;
  for (auto _ : state) {
    for (const std::string& m : stream().messages) {
      if (!decoder.decode(m).ok()) state.SkipWithError("decode failed");
      decoder.frameInto(frame);
      players += frame.players.size();
    }
    benchmark::DoNotOptimize(players);
  }
  if (players != static_cast<std::size_t>(state.iterations()) * stream().messages.size() * 22) {
    state.SkipWithError("expected 22 robots in every frame");
  }
  setCounters(state);
}

// Decode only (scene graph and game state kept), no Frame extraction.
void DecodeOnly(benchmark::State& state) {
  MonitorDecoder decoder;
  for (auto _ : state) {
    for (const std::string& m : stream().messages) {
      if (!decoder.decode(m).ok()) state.SkipWithError("decode failed");
    }
  }
  setCounters(state);
}

// Repetitions: the machine is shared, so the JSON keeps each benchmark's best repetition
// (the one least disturbed by other processes); the table shows them all.
BENCHMARK(RawScan)->Unit(benchmark::kMillisecond)->MinTime(0.3)->Repetitions(5);
BENCHMARK(DecodeToFrames)->Unit(benchmark::kMillisecond)->MinTime(0.5)->Repetitions(5);
BENCHMARK(DecodeOnly)->Unit(benchmark::kMillisecond)->MinTime(0.3)->Repetitions(5);

// Prints the usual table and keeps each benchmark's best rates for the JSON line.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      double& bytes = bytesPerSecond[r.run_name.function_name];
      double& items = itemsPerSecond[r.run_name.function_name];
      bytes = std::max(bytes, static_cast<double>(r.counters.at("bytes_per_second")));
      items = std::max(items, static_cast<double>(r.counters.at("items_per_second")));
    }
  }
  std::map<std::string, double> bytesPerSecond, itemsPerSecond;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const SynthStream& s = stream();
  std::printf("stream: %zu messages, %.2f MB; full state %zu B, mean delta %zu B, 22 robots\n",
              s.messages.size(), s.bytes / 1e6, s.fullBytes, s.deltaBytes);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double mb = 1e6;
  const double raw = reporter.bytesPerSecond["RawScan"] / mb;
  const double frames = reporter.bytesPerSecond["DecodeToFrames"] / mb;
  const double decode = reporter.bytesPerSecond["DecodeOnly"] / mb;
  const double msgs = reporter.itemsPerSecond["DecodeToFrames"];
  std::printf("decode into Frames: %.0f MB/s, %.0f messages/s; raw scan %.0f MB/s; ratio %.2f\n",
              frames, msgs, raw, raw > 0 ? frames / raw : 0.0);
  std::printf(
      "{\"benchmark\":\"parse\",\"robots\":22,\"stream_bytes\":%zu,\"messages\":%zu,"
      "\"full_state_bytes\":%zu,\"mean_delta_bytes\":%zu,\"frames_mb_per_s\":%.1f,"
      "\"frames_messages_per_s\":%.0f,\"decode_only_mb_per_s\":%.1f,"
      "\"baseline_raw_scan_mb_per_s\":%.1f,\"ratio_to_raw_scan\":%.3f,\"target_mb_per_s\":400}\n",
      s.bytes, s.messages.size(), s.fullBytes, s.deltaBytes, frames, msgs, decode, raw,
      raw > 0 ? frames / raw : 0.0);
  const double stream = reporter.itemsPerSecond["PerceptStream"];
  const double general = reporter.itemsPerSecond["PerceptGeneral"];
  std::printf(
      "percepts (embedded server, 22 players): streaming %.0f messages/s, tree %.0f "
      "messages/s, ratio %.2f\n",
      stream, general, general > 0 ? stream / general : 0.0);
  std::printf(
      "{\"benchmark\":\"parse_percept\",\"stream_messages_per_s\":%.0f,"
      "\"baseline\":\"tree reader (parsePerceptGeneral)\",\"tree_messages_per_s\":%.0f,"
      "\"ratio\":%.2f}\n",
      stream, general, general > 0 ? stream / general : 0.0);
  benchmark::Shutdown();
  return 0;
}
