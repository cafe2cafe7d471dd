// The monitor decoder's limits (docs/reliability.md) on the real capture: the full scene of
// message 275 holds 367 nodes, 6 robots and nests 6 lists deep; each limit refuses it one step
// below that, accepts it at the value, and the defaults accept it with room to spare.
#include <gtest/gtest.h>

#include <string>

#include "fixture_replay.h"

namespace scorpius::protocol {
namespace {

const std::string& fullScene275() {
  static const std::string p = [] {
    auto r = readMonitorCapture(test::fixturePath("rcssserver3d-monitor-sample.txt"));
    return r ? r->messages.at(275).payload : std::string();
  }();
  return p;
}

Status decodeWith(const MonitorLimits& limits, const std::string& payload) {
  MonitorDecoder d(limits);
  d.setNextMessageIndex(275);
  return d.decode(payload);
}

TEST(MonitorLimits, TheDefaultsAcceptTheRealFullScene) {
  MonitorDecoder d;
  ASSERT_TRUE(d.decode(fullScene275())) << "defaults";
  EXPECT_EQ(d.scene().nodes().size(), 367U);  // fixture README: 39,771 B, 6 robots
  EXPECT_EQ(d.frame().players.size(), 6U);
  EXPECT_EQ(d.limits().maxSceneNodes, kDefaultMaxSceneNodes);
}

TEST(MonitorLimits, SceneNodesOverTheLimitFailWithOneLine) {
  MonitorLimits at;
  at.maxSceneNodes = 367;
  EXPECT_TRUE(decodeWith(at, fullScene275()));
  MonitorLimits below;
  below.maxSceneNodes = 366;
  const Status s = decodeWith(below, fullScene275());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message.rfind("monitor message 275: byte ", 0), 0U) << s.error().message;
  EXPECT_NE(s.error().message.find("scene has more than 366 nodes (the limit)"), std::string::npos)
      << s.error().message;
}

TEST(MonitorLimits, RobotsOverTheLimitDropTheSceneUntilTheNextFullOne) {
  MonitorLimits five;
  five.maxRobots = 5;
  MonitorDecoder d(five);
  d.setNextMessageIndex(275);
  const Status s = d.decode(fullScene275());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("scene has 6 robots, more than the limit of 5"),
            std::string::npos)
      << s.error().message;
  EXPECT_EQ(s.error().message.find('\n'), std::string::npos);
  EXPECT_FALSE(d.hasScene());
  MonitorLimits six;
  six.maxRobots = 6;
  EXPECT_TRUE(decodeWith(six, fullScene275()));
}

TEST(MonitorLimits, NestingDeeperThanTheLimitIsRefused) {
  MonitorLimits shallow;
  shallow.maxDepth = 5;
  const Status s = decodeWith(shallow, fullScene275());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("nesting deeper than 5 levels"), std::string::npos)
      << s.error().message;
  MonitorLimits six;
  six.maxDepth = 6;
  EXPECT_TRUE(decodeWith(six, fullScene275()));
}

// A hostile message of empty nodes: 100,000 of them cost 400 KB on the wire and would be
// 100,000 scene nodes; the default limit stops them at the first node past it.
TEST(MonitorLimits, AFloodOfEmptyNodesStopsAtTheDefaultLimit) {
  std::string flood = "((time 0))(RSG 0 1)(";
  for (int i = 0; i < 100000; ++i) flood += "(nd)";
  flood += ")";
  MonitorDecoder d;
  const Status s = d.decode(flood);
  ASSERT_FALSE(s);
  const std::string expected =
      "monitor message 0: byte " + std::to_string(20 + 4 * kDefaultMaxSceneNodes + 1) +
      ": scene has more than " + std::to_string(kDefaultMaxSceneNodes) + " nodes (the limit)";
  EXPECT_EQ(s.error().message, expected);
  EXPECT_FALSE(d.hasScene());
}

}  // namespace
}  // namespace scorpius::protocol
