// Bad input built from real payloads: truncation, unbalanced parentheses, shape mismatch,
// NaN/inf, unknown predicates, binary junk. Always a one-line error with message index and
// byte offset, never a crash or a hang, and a resync at the next full scene.
#include <gtest/gtest.h>

#include <random>

#include "fixture_replay.h"
#include "protocol/framing.h"

namespace scorpius::protocol {
namespace {

const MonitorCapture& sample() {
  static const MonitorCapture c = [] {
    auto r = readMonitorCapture(test::fixturePath("rcssserver3d-monitor-sample.txt"));
    return r.ok() ? std::move(*r) : MonitorCapture{};
  }();
  return c;
}
const std::string& payload(std::size_t i) {
  return sample().messages.at(i).payload;
}

// Decodes messages 0..n-1 so the decoder holds the scene of message n-1.
void decodeUpTo(MonitorDecoder& d, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) ASSERT_TRUE(d.decode(payload(i)).ok()) << i;
}

bool isOneLine(const std::string& s) {
  return s.find('\n') == std::string::npos && !s.empty();
}

TEST(MonitorErrors, TruncatedMessagesFailWithAnOffsetInsideTheCut) {
  MonitorDecoder ref;
  decodeUpTo(ref, 140);
  const std::string& full = payload(140);
  for (std::size_t cut = 0; cut < full.size(); cut += 37) {
    MonitorDecoder d;
    decodeUpTo(d, 140);
    Status s = d.decode(std::string_view(full).substr(0, cut));
    ASSERT_FALSE(s.ok()) << "cut at " << cut;
    const std::string& m = s.error().message;
    EXPECT_EQ(m.rfind("monitor message 140: byte ", 0), 0u) << m;
    EXPECT_TRUE(isOneLine(m));
    const auto offset = std::stoul(m.substr(std::string("monitor message 140: byte ").size()));
    EXPECT_LE(offset, cut) << m;
    // The next full scene brings everything back.
    d.setNextMessageIndex(275);
    ASSERT_TRUE(d.decode(payload(275)).ok());
    EXPECT_TRUE(d.hasScene());
    EXPECT_EQ(d.frame().players.size(), 6u);
  }
}

TEST(MonitorErrors, UnbalancedParenthesesAreReported) {
  MonitorDecoder d;
  decodeUpTo(d, 3);
  std::string extra = payload(3) + ")";
  Status s = d.decode(extra);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "monitor message 3: byte 336: unexpected ')' with no open list");
  std::string missing = payload(4);
  missing.erase(missing.size() - 1);
  s = d.decode(missing);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(
      s.error().message.rfind("monitor message 4: byte 335: expected ')' to close '(' at byte", 0),
      0u)
      << s.error().message;
}

TEST(MonitorErrors, ADeltaOfAnotherShapeIsAShapeError) {
  MonitorDecoder d;
  decodeUpTo(d, 1);  // the empty field, 36 top-level nodes
  d.setNextMessageIndex(140);
  Status s = d.decode(payload(140));  // a delta of the 42-node scene
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("monitor message 140: byte "), std::string::npos);
  EXPECT_NE(s.error().message.find("more top-level nodes than the full scene (36)"),
            std::string::npos)
      << s.error().message;
  EXPECT_FALSE(d.hasScene());
  // Until a full scene arrives, deltas are refused.
  s = d.decode(payload(2));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("delta without a preceding full scene"), std::string::npos);
  ASSERT_TRUE(d.decode(payload(0)).ok());
  EXPECT_TRUE(d.decode(payload(2)).ok());
}

TEST(MonitorErrors, ADeltaWithAMissingChildNamesTheNode) {
  MonitorDecoder d;
  decodeUpTo(d, 2);
  std::string delta = payload(2);
  const std::string goal = "(nd(nd(nd StaticMesh))(nd)(nd)(nd)(nd)(nd)(nd))";
  const std::size_t at = delta.find(goal);
  ASSERT_NE(at, std::string::npos);
  delta.replace(at, goal.size(), "(nd(nd(nd StaticMesh))(nd)(nd)(nd)(nd)(nd))");
  Status s = d.decode(delta);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("fewer children than the 7 of the full scene"),
            std::string::npos)
      << s.error().message;
}

TEST(MonitorErrors, NonFiniteTransformsAreRejectedAtTheirOffset) {
  for (const char* bad : {"nan", "inf", "-inf"}) {
    std::string rsg = payload(0);
    const std::string slt = "(SLT 1 0 0 0 0 1 0 0 0 0 1 0 -10 10 10 1)";
    const std::size_t at = rsg.find(slt);
    ASSERT_NE(at, std::string::npos);
    rsg.replace(at + 5, 1, bad);
    MonitorDecoder d;
    Status s = d.decode(rsg);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, "monitor message 0: byte " + std::to_string(at + 5) +
                                     ": non-finite value '" + bad + "' in SLT");
    EXPECT_FALSE(d.hasScene());
  }
}

TEST(MonitorErrors, UnknownPredicatesAndPropertiesAreCountedNotFatal) {
  std::string msg = payload(0);
  msg.insert(1, "(future_predicate 1 (x y))(another)");
  const std::size_t ball = msg.find("(load models/soccerball.obj)");
  msg.insert(ball, "(setGlow 1 2)");
  MonitorDecoder d;
  ASSERT_TRUE(d.decode(msg).ok());
  EXPECT_EQ(d.state().unknownPredicates, 2u);
  EXPECT_EQ(d.scene().unknownItems(), 1u);
  EXPECT_EQ(d.unknownItems(), 3u);
  EXPECT_EQ(d.field().length_m, 30.0);
  EXPECT_NEAR(d.frame().ball.pos_m.z(), 0.0403, 1e-4);
}

TEST(MonitorErrors, BinaryJunkNeverCrashes) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 200; ++trial) {
    std::string junk(static_cast<std::size_t>(1 + trial * 13), '\0');
    for (char& c : junk) c = static_cast<char>(byte(rng));
    MonitorDecoder d;
    Status s = d.decode(junk);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message.rfind("monitor message 0: byte ", 0), 0u);
    EXPECT_TRUE(isOneLine(s.error().message));
  }
  MonitorDecoder d;
  Status s = d.decode(payload(0) + std::string("\x00\x01garbage", 9));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "monitor message 0: byte 4565: unexpected byte 0x00");
  s = d.decode(payload(1) + "(extra)");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("expected the end of the message"), std::string::npos);
}

TEST(MonitorErrors, RandomMutationsOfRealPayloadsNeverCrash) {
  std::mt19937 rng(11);
  const char alphabet[] = "()  0123456789.-enaTRFSLTnd\x01\xff";
  std::uniform_int_distribution<std::size_t> pick(0, sizeof alphabet - 2);
  MonitorDecoder d;
  std::size_t failures = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const std::size_t i = static_cast<std::size_t>(trial) % 300;
    std::string m = payload(i);
    std::uniform_int_distribution<std::size_t> pos(0, m.size() - 1);
    for (int k = 0; k < 3; ++k) m[pos(rng)] = alphabet[pick(rng)];
    Status s = d.decode(m);
    if (!s.ok()) {
      ++failures;
      EXPECT_TRUE(isOneLine(s.error().message));
    }
    if (d.hasScene()) {
      const Frame f = d.frame();
      EXPECT_LE(f.players.size(), 6u);
    }
  }
  EXPECT_GT(failures, 0u);
}

TEST(MonitorErrors, StartingMidStreamResyncsAtTheNextFullScene) {
  MonitorDecoder reference;
  decodeUpTo(reference, 200);
  MonitorDecoder late;
  std::size_t refused = 0;
  for (std::size_t i = 140; i < 200; ++i) {
    late.setNextMessageIndex(i);
    if (!late.decode(payload(i)).ok()) ++refused;
  }
  EXPECT_EQ(refused, 60u);  // no full scene between 140 and 200: every delta is refused
  late.setNextMessageIndex(275);
  ASSERT_TRUE(late.decode(payload(275)).ok());
  for (std::size_t i = 276; i < 300; ++i) {
    late.setNextMessageIndex(i);
    ASSERT_TRUE(late.decode(payload(i)).ok());
  }
  decodeUpTo(reference, 0);
  for (std::size_t i = 200; i < 300; ++i) ASSERT_TRUE(reference.decode(payload(i)).ok());
  const Frame a = late.frame();
  const Frame b = reference.frame();
  ASSERT_EQ(a.players.size(), b.players.size());
  for (std::size_t k = 0; k < a.players.size(); ++k) {
    EXPECT_EQ(a.players[k].id, b.players[k].id);
    EXPECT_EQ(a.players[k].pos_m, b.players[k].pos_m);
  }
  EXPECT_EQ(a.ball.pos_m, b.ball.pos_m);
  // Score and names are in every full state, so they are right after the resync too.
  EXPECT_EQ(a.game.scoreLeft, 2);
  EXPECT_EQ(a.game.teamRight, "RightTeam");
}

TEST(MonitorErrors, FramedFixtureStreamWithAHugePrefixStopsCleanly) {
  std::string stream;
  for (std::size_t i = 0; i < 20; ++i) ASSERT_TRUE(appendFrame(stream, payload(i)).ok());
  stream += std::string("\x7f\xff\xff\xff", 4);
  FrameAssembler a;
  Status fed = a.feed(stream);
  ASSERT_FALSE(fed.ok());
  EXPECT_NE(fed.error().message.find("message 20: length prefix 2147483647 exceeds the cap"),
            std::string::npos);
  MonitorDecoder d;
  std::string p;
  std::size_t n = 0;
  while (a.pop(p)) {
    ASSERT_TRUE(d.decode(p).ok());
    ++n;
  }
  EXPECT_EQ(n, 20u);
  EXPECT_EQ(d.frame().players.size(), 1u);  // message 19: L1 has joined
}

}  // namespace
}  // namespace scorpius::protocol
