// Our agents' overlays in the RoboViz drawing protocol (roboviz-drawing-protocol.md): the set
// naming and swap of section 6, the 512-byte limit of section 1, and the round trip through our
// own RoboViz receiver over real UDP.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "monitor/embedded_match.h"
#include "monitor/roboviz_emitter.h"
#include "monitor/roboviz_receiver.h"
#include "monitor/sim_setup.h"
#include "protocol/roboviz_scene.h"

namespace scorpius::cli {
namespace {

using protocol::RoboVizCommand;
using protocol::RvShape;
using protocol::RvShapeKind;

// Every trace of a short seeded embedded match after the kick-off: real decisions with pass
// candidates, ball paths and strategic areas.
const std::vector<DecisionTrace>& matchTraces() {
  static const std::vector<DecisionTrace> traces = [] {
    MatchConfig c;
    c.params = simParamsFor("").value();
    c.seed = 5;
    c.seconds = 4.0;
    c.left = agent::scorpiusTeam("Scorpius", SCORPIUS_ASSET_DIR);
    c.right = agent::baselineTeam("Baseline", SCORPIUS_ASSET_DIR);
    auto match = EmbeddedMatch::create(c);
    std::vector<DecisionTrace> out;
    if (!match) return out;
    while (!(*match)->finished()) {
      if (!(*match)->step()) break;
    }
    for (Side side : {Side::Left, Side::Right}) {
      for (const DecisionTrace& t : (*match)->traces(side)) out.push_back(t);
    }
    return out;
  }();
  return traces;
}

const DecisionTrace& tracedPlayer(Side side, int unum) {
  for (const DecisionTrace& t : matchTraces()) {
    if (t.player.side == side && t.player.unum == unum) return t;
  }
  static const DecisionTrace none;
  return none;
}

// Polls until the receiver has counted `datagrams` or 5 s passed; false when a poll failed.
bool drainUntil(RoboVizReceiver& receiver, std::uint64_t datagrams) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (receiver.counters().datagrams < datagrams && std::chrono::steady_clock::now() < deadline) {
    if (!receiver.poll()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

TEST(RoboVizEmitter, PrefixesAreZeroPaddedAndTheSwapIsTheSpecsWorkedBytes) {
  EXPECT_EQ(roboVizPlayerPrefix({Side::Left, 7}), "L.07.");
  EXPECT_EQ(roboVizPlayerPrefix({Side::Right, 11}), "R.11.");
  // Section 4.1: swap buffers, prefix "L.01." is 00 00 4C 2E 30 31 2E 00.
  auto bytes =
      protocol::encodeRoboVizCommand(protocol::RvSwap{roboVizPlayerPrefix({Side::Left, 1})});
  ASSERT_TRUE(bytes);
  EXPECT_EQ(*bytes, (std::vector<std::uint8_t>{0x00, 0x00, 0x4C, 0x2E, 0x30, 0x31, 0x2E, 0x00}));
}

TEST(RoboVizEmitter, WorldCommandsBecomeShapesInLayerSetsAndScreenOnesAreLeftOut) {
  render::DrawList list;
  list.setLayer(static_cast<std::uint16_t>(overlays::Layer::Passes));
  list.addLine({0, 0, 0}, {1, 2, 0.5}, {1, 0, 0, 1}, 3.0f);
  list.addPolyline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 0, 1}, 2.0f, true);
  list.addCone({0, 0, 0}, 0.0, 0.3, 5.0, {0, 0.5f, 1, 0.25f});
  list.setLayer(static_cast<std::uint16_t>(overlays::Layer::Areas));
  list.addDisc({-3.5, 1.25, 0}, 2.0, {1, 1, 0, 1}, false, 2.0f);
  list.addDisc({0, 0, 0}, 1.0, {1, 1, 1, 0.5f}, true);
  list.addText({1, 2, 0.5}, "Danger", {1, 1, 1, 1});
  list.setSpace(render::Space::Screen);
  list.addText({10, 10, 0}, "panel", {1, 1, 1, 1});
  list.addConvexPolyFilled({{0, 0, 0}, {100, 0, 0}, {100, 40, 0}}, {0, 0, 0, 0.6f});

  const auto cmds = roboVizShapesOf(list, "L.01.");
  std::vector<RvShape> shapes;
  shapes.reserve(cmds.size());
  for (const auto& c : cmds) shapes.push_back(std::get<RvShape>(c));
  // 1 line + 4 closed-polyline segments + 1 cone polygon + circle + disc polygon + annotation.
  ASSERT_EQ(shapes.size(), 9u);
  EXPECT_EQ(shapes[0].kind, RvShapeKind::Line);
  EXPECT_EQ(shapes[0].set, "L.01.passes.");
  EXPECT_DOUBLE_EQ(shapes[0].points[0].z(), 0.01);  // section 5: ground overlays at z 0.01
  EXPECT_DOUBLE_EQ(shapes[0].points[1].z(), 0.5);
  EXPECT_DOUBLE_EQ(shapes[0].thickness, 3.0);
  EXPECT_EQ(shapes[0].rgba, (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
  for (int i = 1; i <= 4; ++i) EXPECT_EQ(shapes[i].kind, RvShapeKind::Line);
  EXPECT_EQ(shapes[4].points[1], shapes[1].points[0]);  // closed
  const RvShape& cone = shapes[5];
  EXPECT_EQ(cone.kind, RvShapeKind::Polygon);
  EXPECT_EQ(cone.rgba[3], 64);  // only polygons carry alpha
  for (std::size_t i = 1; i < cone.points.size(); ++i) {
    EXPECT_NEAR(cone.points[i].head<2>().norm(), 5.0, 1e-9);
    EXPECT_LE(std::abs(std::atan2(cone.points[i].y(), cone.points[i].x())), 0.3 + 1e-9);
  }
  EXPECT_EQ(shapes[6].kind, RvShapeKind::Circle);
  EXPECT_EQ(shapes[6].set, "L.01.areas.");
  EXPECT_DOUBLE_EQ(shapes[6].size, 2.0);
  EXPECT_EQ(shapes[7].kind, RvShapeKind::Polygon);
  EXPECT_EQ(shapes[8].kind, RvShapeKind::Annotation);
  EXPECT_EQ(shapes[8].text, "Danger");
}

TEST(RoboVizEmitter, ARealPlayersFrameFitsDatagramsAndSwapsOnlyItsOwnPrefix) {
  ASSERT_EQ(matchTraces().size(), 22u);
  const DecisionTrace& l1 = tracedPlayer(Side::Left, 1);
  const DecisionTrace& l10 = tracedPlayer(Side::Left, 10);
  const auto theme = overlays::defaultTheme();
  const auto frame1 = roboVizFrameOf(l1, roboVizLayers(), theme);
  const auto frame10 = roboVizFrameOf(l10, roboVizLayers(), theme);
  ASSERT_GE(frame10.size(), 5u);  // a field player has an area, a home and an action at least
  EXPECT_EQ(std::get<protocol::RvSwap>(frame10.back()).prefix, "L.10.");
  EXPECT_EQ(std::get<protocol::RvAgentAnnotation>(frame10[frame10.size() - 2]).text, l10.action);

  RoboVizReceiver receiver = RoboVizReceiver::open({"127.0.0.1", 0}).value();
  auto feedAll = [&](const std::vector<RoboVizCommand>& cmds) {
    auto datagrams = protocol::encodeRoboVizDatagrams(cmds);
    ASSERT_TRUE(datagrams) << datagrams.error().message;
    for (const auto& d : *datagrams) {
      EXPECT_LE(d.size(), protocol::kRoboVizDatagramLimit);
      receiver.feed(d);
    }
  };
  feedAll(frame10);
  const std::vector<RoboVizCommand> noSwap(frame1.begin(), frame1.end() - 1);
  feedAll(noSwap);
  EXPECT_EQ(receiver.counters().droppedDatagrams, 0u);
  std::size_t front10 = 0;
  for (const auto& [name, set] : receiver.sets().sets()) {
    const bool mine = name.rfind("L.10.", 0) == 0;
    EXPECT_TRUE(mine || name.rfind("L.01.", 0) == 0) << name;
    if (mine) front10 += set.front.size();
    if (!mine) {
      EXPECT_TRUE(set.front.empty()) << name << ": L.01. was never swapped";
    }
  }
  EXPECT_EQ(front10, frame10.size() - 2);
  // Swapping "L.01." must not touch "L.10." (the prefix gotcha of section 6).
  receiver.feed(protocol::encodeRoboVizCommand(frame1.back()).value());
  std::size_t after10 = 0;
  for (const auto& [name, set] : receiver.sets().sets()) {
    if (name.rfind("L.10.", 0) == 0) after10 += set.front.size();
  }
  EXPECT_EQ(after10, front10);
}

TEST(RoboVizEmitter, SendsBothTeamsOverUdpToOurRoboVizReceiver) {
  RoboVizReceiver receiver = RoboVizReceiver::open({"127.0.0.1", 0}).value();
  auto emitter = RoboVizEmitter::open({"127.0.0.1", receiver.port()});
  ASSERT_TRUE(emitter) << emitter.error().message;
  // One player at a time with a poll between, as a live monitor drains each frame: 22 players'
  // frames at once would overflow the receiver's 64 KiB kernel buffer (UDP drops silently).
  for (const DecisionTrace& t : matchTraces()) {
    emitter->emit(std::span(&t, 1));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_TRUE(receiver.poll());
  }
  const auto& sent = emitter->counters();
  EXPECT_EQ(sent.frames, 22u);
  EXPECT_EQ(sent.udp.failed, 0u);
  ASSERT_TRUE(drainUntil(receiver, sent.udp.datagrams));
  EXPECT_EQ(receiver.counters().datagrams, sent.udp.datagrams);
  EXPECT_EQ(receiver.counters().droppedDatagrams, 0u);
  EXPECT_EQ(receiver.counters().oversize, 0u);
  const protocol::RvVisible visible = receiver.sets().visible();
  EXPECT_EQ(visible.shapes.size(), sent.shapes);  // every shape, each in a swapped set
  ASSERT_EQ(visible.agentAnnotations.size(), 22u);
  EXPECT_EQ(visible.agentAnnotations.front().agent, (PlayerId{Side::Left, 1}));
  EXPECT_EQ(visible.agentAnnotations.back().agent, (PlayerId{Side::Right, 11}));
  bool sawRight = false;
  for (const RvShape& s : visible.shapes) sawRight = sawRight || s.set.rfind("R.", 0) == 0;
  EXPECT_TRUE(sawRight);
}

TEST(SendBudget, TakesWholeGroupsUpToTheBurstThenTheRate) {
  SendBudget budget(100, 10);  // 100 datagrams/s, 10 back to back
  EXPECT_TRUE(budget.admit(6, 0.0));
  EXPECT_FALSE(budget.admit(6, 0.0));  // 4 left: a 6-datagram frame waits, it is never split
  EXPECT_TRUE(budget.admit(4, 0.0));
  EXPECT_FALSE(budget.admit(1, 0.0));
  EXPECT_FALSE(budget.admit(6, 0.05));  // 5 tokens after 50 ms
  EXPECT_TRUE(budget.admit(6, 0.06));   // 6 after 60 ms
  EXPECT_TRUE(budget.admit(25, 1.0));   // larger than the burst: sent when the bucket is full
  EXPECT_FALSE(budget.admit(1, 1.1));   // ... and paid back: -15 + 10 tokens
  EXPECT_TRUE(budget.admit(1, 1.2));
  SendBudget none(0, 10);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(none.admit(50, 0.0));
}

// One real cycle of 22 players (about 185 datagrams) fits the default burst, so a real-time
// match (one cycle per 0.02 s) loses no frame; the same frames 200 times faster than real time (an
// embedded match) are cut to the default rate, whole frames only.
TEST(RoboVizEmitter, TheDefaultLimitPassesRealTimeAndCutsAFastMatchToTheRate) {
  ASSERT_EQ(matchTraces().size(), 22u);
  RoboVizReceiver sink = RoboVizReceiver::open({"127.0.0.1", 0}).value();  // never read
  auto realTime = RoboVizEmitter::open({"127.0.0.1", sink.port()});
  ASSERT_TRUE(realTime) << realTime.error().message;
  for (int cycle = 0; cycle < 10; ++cycle) realTime->emit(matchTraces(), cycle * 0.02);
  EXPECT_EQ(realTime->counters().overRateFrames, 0u);
  EXPECT_EQ(realTime->counters().frames, 10u * 22u);
  const double perCycle = static_cast<double>(realTime->counters().udp.datagrams) / 10.0;
  EXPECT_LE(perCycle, kRoboVizSendBurst);
  EXPECT_LE(perCycle / 0.02, kDefaultRoboVizSendRate);

  auto fast = RoboVizEmitter::open({"127.0.0.1", sink.port()});
  ASSERT_TRUE(fast);
  for (int cycle = 0; cycle < 200; ++cycle) fast->emit(matchTraces(), cycle * 0.0001);
  const auto& c = fast->counters();
  EXPECT_EQ(c.frames + c.overRateFrames, 200u * 22u);
  EXPECT_GT(c.overRateFrames, 0u);
  // 0.0199 s at 10,000/s plus the burst, and at most one frame's excess: 414 of 37,000 wanted.
  const double allowed = 0.0199 * kDefaultRoboVizSendRate + kRoboVizSendBurst;
  EXPECT_LE(static_cast<double>(c.udp.datagrams), allowed + 16);
  EXPECT_GE(static_cast<double>(c.udp.datagrams), allowed - 16);
  EXPECT_NE(roboVizSummary(*fast).find("over the rate limit of 10000/s (--roboviz-rate)"),
            std::string::npos)
      << roboVizSummary(*fast);
}

// Over the limit every frame that arrives is whole: its shapes are all shown after its swap.
TEST(RoboVizEmitter, FramesOverTheRateAreDroppedWholeAndCounted) {
  RoboVizReceiver receiver = RoboVizReceiver::open({"127.0.0.1", 0}).value();
  auto emitter = RoboVizEmitter::open({"127.0.0.1", receiver.port()}, {40, 40});
  ASSERT_TRUE(emitter) << emitter.error().message;
  for (const DecisionTrace& t : matchTraces()) {
    emitter->emit(std::span(&t, 1), 0.0);  // all at one instant: only the burst goes out
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_TRUE(receiver.poll());
  }
  const auto& sent = emitter->counters();
  EXPECT_GT(sent.frames, 3u);
  EXPECT_GT(sent.overRateFrames, 0u);
  EXPECT_EQ(sent.frames + sent.overRateFrames, 22u);
  EXPECT_LE(sent.udp.datagrams, 40u);
  EXPECT_GT(sent.overRateDatagrams, 0u);
  ASSERT_TRUE(drainUntil(receiver, sent.udp.datagrams));
  EXPECT_EQ(receiver.counters().datagrams, sent.udp.datagrams);
  const protocol::RvVisible visible = receiver.sets().visible();
  EXPECT_EQ(visible.agentAnnotations.size(), sent.frames);  // every frame sent kept its swap
  EXPECT_EQ(visible.shapes.size(), sent.shapes);
}

TEST(RoboVizEmitter, ABadTargetIsOneLineNamingIt) {
  auto emitter = RoboVizEmitter::open({"not-an-ip", 32769});
  ASSERT_FALSE(emitter);
  EXPECT_NE(emitter.error().message.find("not-an-ip:32769"), std::string::npos)
      << emitter.error().message;
}

}  // namespace
}  // namespace scorpius::cli
