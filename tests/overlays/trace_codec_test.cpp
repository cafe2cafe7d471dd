// The decision-trace format: round trips through bytes, the file and UDP unchanged; errors name
// the offset; the timeline aligns traces to frame times.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "monitor/trace_receiver.h"
#include "overlay_scene.h"
#include "protocol/trace_codec.h"

namespace scorpius::overlays::testing {
namespace {

using protocol::decodeTrace;
using protocol::encodeTrace;

// Field-by-field equality through the encoder: two traces are equal when their full
// encodings are (the format covers every field, which the size check below pins).
std::vector<std::uint8_t> bytesOf(const DecisionTrace& t) {
  auto b = encodeTrace(t);
  EXPECT_TRUE(b.ok());
  return b.ok() ? *b : std::vector<std::uint8_t>{};
}

TEST(TraceCodec, RoundTripIsExact) {
  for (const DecisionTrace& t : overlayTraces()) {
    const auto bytes = bytesOf(t);
    auto back = decodeTrace(bytes);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(bytesOf(*back), bytes);
    EXPECT_EQ(back->player, t.player);
    EXPECT_EQ(back->pass.candidates.size(), t.pass.candidates.size());
    EXPECT_EQ(back->ballPath_m, t.ballPath_m);
    EXPECT_EQ(back->strategy.membership, t.strategy.membership);
    EXPECT_EQ(back->say, t.say);
  }
  const DecisionTrace holder = overlayTraces()[9];
  auto back = decodeTrace(bytesOf(holder));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->pass.candidates[2].refusal, Refusal::Intercepted);
  EXPECT_EQ(back->shoot.targets[3].dt_s, 0.41);
  EXPECT_EQ(back->dribble.opponentsInCone.at(0), (PlayerId{Side::Right, 7}));
  EXPECT_EQ(back->skills.at(1).state, "GoBehindBall");
  EXPECT_EQ(back->checks.at(1).reason, "secure to 7, risk 0.08");
}

TEST(TraceCodec, ErrorsNameTheOffset) {
  auto bytes = bytesOf(overlayTraces()[9]);
  const auto truncated = std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 40);
  auto r = decodeTrace(truncated, "udp");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("udp:"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("record ends inside"), std::string::npos);
  auto wrongVersion = bytes;
  wrongVersion[2] = 9;
  EXPECT_EQ(decodeTrace(wrongVersion, "udp").error().message,
            "udp:2: trace format version 9, this build reads 1");
  auto badEnum = bytes;
  badEnum[4] = 7;  // player.side
  EXPECT_EQ(decodeTrace(badEnum, "f").error().message, "f:4: enum value 7 out of range");
  bytes.push_back(0);
  EXPECT_NE(decodeTrace(bytes).error().message.find("1 trailing bytes"), std::string::npos);
}

TEST(TraceCodec, MutatedRecordsNeverCrash) {
  std::mt19937 rng(7);
  const auto seed = bytesOf(overlayTraces()[9]);
  int decoded = 0;
  for (int i = 0; i < 3000; ++i) {
    auto b = seed;
    b[4 + rng() % (b.size() - 4)] = static_cast<std::uint8_t>(rng());
    if (rng() % 4 == 0) b.resize(4 + rng() % (b.size() - 4));
    decoded += decodeTrace(b).ok() ? 1 : 0;
  }
  EXPECT_LT(decoded, 3000);  // counts and enums out of range are caught
}

TEST(TraceCodec, DatagramsAreTrimmedToTheCap) {
  DecisionTrace t = overlayTraces()[9];
  for (int i = 0; i < 400; ++i) t.checks.push_back({"Check" + std::to_string(i), true, "ok"});
  auto full = protocol::encodeTraceDatagram(t, 65000);
  ASSERT_TRUE(full.ok());
  EXPECT_FALSE(full->trimmed);
  auto capped = protocol::encodeTraceDatagram(t, 2048);
  ASSERT_TRUE(capped.ok()) << capped.error().message;
  EXPECT_TRUE(capped->trimmed);
  EXPECT_LE(capped->bytes.size(), 2048U);
  auto back = decodeTrace(capped->bytes);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->checks.empty());
  EXPECT_EQ(back->pass.candidates.size(), 4U);
  EXPECT_FALSE(protocol::encodeTraceDatagram(t, 200).ok());
}

TEST(TraceCodec, FileRoundTrip) {
  const auto path = std::filesystem::path(SCORPIUS_BINARY_DIR) / "overlays_test.traces";
  const auto traces = overlayTraces();
  {
    auto writer = protocol::TraceFileWriter::open(path);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    for (const auto& t : traces) ASSERT_TRUE(writer->write(t).ok());
    ASSERT_TRUE(writer->flush().ok());
  }
  auto back = protocol::readTraceFile(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), traces.size());
  for (std::size_t i = 0; i < traces.size(); ++i)
    EXPECT_EQ(bytesOf((*back)[i]), bytesOf(traces[i]));
  // A file cut inside a record is an error naming the record's offset, not a short list.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 3);
  auto cut = protocol::readTraceFile(path);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("file ends inside a record"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(TraceReceiver, UdpLoopbackRoundTripAndDroppedGarbage) {
  auto receiver = cli::TraceReceiver::open({"127.0.0.1", 0});
  ASSERT_TRUE(receiver.ok()) << receiver.error().message;
  auto sender = cli::UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(sender.ok());
  const auto traces = overlayTraces();
  const std::vector<std::uint8_t> garbage = {'S', 'X', 1, 0};
  ASSERT_TRUE(sender->sendTo("127.0.0.1", receiver->port(), garbage).ok());
  for (const auto& t : traces) {
    auto d = protocol::encodeTraceDatagram(t);
    ASSERT_TRUE(d.ok());
    ASSERT_TRUE(sender->sendTo("127.0.0.1", receiver->port(), d->bytes).ok());
  }
  std::vector<DecisionTrace> got;
  for (int tries = 0; tries < 200 && got.size() < traces.size(); ++tries) {
    auto batch = receiver->poll();
    ASSERT_TRUE(batch.ok()) << batch.error().message;
    got.insert(got.end(), batch->begin(), batch->end());
    if (got.size() < traces.size()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(got.size(), traces.size());
  for (std::size_t i = 0; i < traces.size(); ++i) EXPECT_EQ(bytesOf(got[i]), bytesOf(traces[i]));
  EXPECT_EQ(receiver->counters().dropped, 1U);
  EXPECT_EQ(receiver->counters().decoded, traces.size());
  const auto log = receiver->takeLog();
  ASSERT_EQ(log.size(), 1U);
  EXPECT_EQ(log[0], "trace-udp:0: not a decision trace (magic is not \"ST\")");
}

TEST(TraceTimeline, AlignsTracesToFrameTimes) {
  cli::TraceTimeline timeline(0.5);
  DecisionTrace a = overlayTraces()[0];
  for (const double t : {10.0, 10.06, 10.12}) {
    a.time_s = t;
    timeline.add(a);
  }
  EXPECT_EQ(timeline.at(9.9).size(), 0U);
  ASSERT_EQ(timeline.at(10.1).size(), 1U);
  EXPECT_EQ(timeline.at(10.1)[0].time_s, 10.06);
  EXPECT_EQ(timeline.at(10.7).size(), 0U);  // older than maxAge
  timeline.forgetBefore(10.1);
  EXPECT_EQ(timeline.size(), 1U);
}

}  // namespace
}  // namespace scorpius::overlays::testing
