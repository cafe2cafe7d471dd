// The real rcssserver3d 0.7.3 monitor capture: every fact of fixtures/README.md section 1.3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "fixture_replay.h"
#include "protocol/sexpr.h"

namespace scorpius::protocol {
namespace {

using test::findPlayer;
using test::Replay;

constexpr double kMm = 1e-3;

class MonitorSample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    replay_ = new Replay(test::replayCapture("rcssserver3d-monitor-sample.txt"));
  }
  static void TearDownTestSuite() {
    delete replay_;
    replay_ = nullptr;
  }
  static const test::Snapshot& at(std::size_t i) { return replay_->snapshots.at(i); }
  static Replay* replay_;
};
Replay* MonitorSample::replay_ = nullptr;

TEST_F(MonitorSample, EveryMessageDecodes) {
  EXPECT_TRUE(replay_->errors.empty()) << replay_->errors.front();
  ASSERT_EQ(replay_->snapshots.size(), 300u);
  for (std::size_t i = 0; i < 300; ++i) EXPECT_EQ(at(i).index, i);
}

TEST_F(MonitorSample, PayloadsAreThreeExpressionsWithMatchingLengths) {
  ASSERT_EQ(replay_->capture.messages.size(), 300u);
  SExprTree tree;
  for (const CapturedMessage& m : replay_->capture.messages) {
    ASSERT_TRUE(m.declaredLength.has_value());
    EXPECT_EQ(*m.declaredLength, m.payload.size());
    ASSERT_TRUE(parseSExprInto(m.payload, tree).ok());
    EXPECT_EQ(tree.root().size(), 3u) << "message " << m.index;
  }
}

TEST_F(MonitorSample, NumericFormsOfTheServerOccurAndParse) {
  std::set<std::string_view> wanted = {"-8.74228e-08", "-0", "6.27999"};
  std::set<std::string_view> seen;
  SExprTree tree;
  for (const CapturedMessage& m : replay_->capture.messages) {
    ASSERT_TRUE(parseSExprInto(m.payload, tree).ok());
    for (const SNode& n : tree.nodes()) {
      if (!n.isList && wanted.count(n.atom)) {
        seen.insert(*wanted.find(n.atom));
        EXPECT_TRUE(parseDouble(n.atom).has_value());
      }
    }
  }
  EXPECT_EQ(seen, wanted);
}

TEST_F(MonitorSample, SixteenFullScenesAndDeltasOfTheSameShape) {
  const std::set<std::uint64_t> expectedRsg = {0,  12, 13, 27, 28, 42, 43, 57,
                                               58, 59, 73, 74, 75, 90, 91, 275};
  std::set<std::uint64_t> rsg;
  std::set<std::size_t> shapes;
  std::size_t rds = 0;
  std::size_t lastFullTop = 0;
  for (const auto& s : replay_->snapshots) {
    if (s.kind == MonitorMessageKind::Full) {
      rsg.insert(s.index);
      lastFullTop = s.topLevel;
      shapes.insert(s.topLevel);
    } else {
      ++rds;
      EXPECT_EQ(s.topLevel, lastFullTop);  // the decoder also checked every child count
    }
  }
  EXPECT_EQ(rsg, expectedRsg);
  EXPECT_EQ(rds, 284u);
  EXPECT_EQ(shapes, (std::set<std::size_t>{36, 37, 38, 39, 40, 41, 42}));
  EXPECT_EQ(at(0).payloadBytes, 4565u);
  EXPECT_EQ(at(2).payloadBytes, 336u);
  EXPECT_EQ(at(275).payloadBytes, 39771u);
}

TEST_F(MonitorSample, GameStateIsKeptAcrossDeltas) {
  for (const auto& s : replay_->snapshots) {
    const GameState& g = s.frame.game;
    const PlayMode mode = s.index < 131   ? PlayMode::BeforeKickOff
                          : s.index < 181 ? PlayMode::KickOffLeft
                                          : PlayMode::PlayOn;
    EXPECT_EQ(g.playMode, mode) << "message " << s.index;
    EXPECT_EQ(g.half, 1);
    EXPECT_EQ(g.scoreLeft, s.index >= 266 ? 2 : 0) << "message " << s.index;
    EXPECT_EQ(g.scoreRight, s.index >= 266 ? 1 : 0) << "message " << s.index;
    EXPECT_EQ(g.teamLeft, s.index >= 13 ? "LeftTeam" : "");
    EXPECT_EQ(g.teamRight, s.index >= 59 ? "RightTeam" : "");
    if (s.index <= 130) {
      EXPECT_EQ(g.time_s, 0.0);
    }
  }
  EXPECT_DOUBLE_EQ(at(131).frame.game.time_s, 0.04);
  EXPECT_DOUBLE_EQ(at(299).frame.game.time_s, 6.75999);
}

TEST_F(MonitorSample, EnvironmentPredicatesFillTheFieldGeometry) {
  const FieldGeometry& f = at(0).frame.field;
  EXPECT_EQ(f.length_m, 30.0);
  EXPECT_EQ(f.width_m, 20.0);
  EXPECT_EQ(f.goalWidth_m, 2.1);
  EXPECT_EQ(f.goalDepth_m, 0.6);
  EXPECT_EQ(f.goalHeight_m, 0.8);
  EXPECT_EQ(f.ballRadius_m, 0.042);
  EXPECT_EQ(f.ballMass_kg, 0.026);
  EXPECT_EQ(f.freeKickDistance_m, 2.0);
}

TEST_F(MonitorSample, RobotsAppearOneByOneWithTheirIdentity) {
  std::size_t previous = 0;
  std::set<std::uint64_t> withoutSide;
  for (const auto& s : replay_->snapshots) {
    EXPECT_GE(s.frame.players.size(), previous) << "message " << s.index;
    previous = s.frame.players.size();
    for (const Player& p : s.frame.players) {
      EXPECT_EQ(p.kind, BodyKind::Nao);
      if (p.id.side == Side::Unknown) {
        withoutSide.insert(s.index);
        EXPECT_EQ(p.id.unum, 0);
      }
    }
  }
  EXPECT_EQ(at(11).frame.players.size(), 0u);
  EXPECT_EQ(previous, 6u);
  EXPECT_EQ(withoutSide, (std::set<std::uint64_t>{12, 27, 42, 58, 74, 90}));
  const Frame& last = at(299).frame;
  const std::pair<Side, int> ids[] = {{Side::Left, 1},  {Side::Left, 2},  {Side::Left, 3},
                                      {Side::Right, 1}, {Side::Right, 2}, {Side::Right, 3}};
  for (const auto& [side, unum] : ids) {
    const Player* p = findPlayer(last, side, unum);
    ASSERT_NE(p, nullptr) << sideName(side) << unum;
    EXPECT_EQ(p->robotType, unum - 1);
  }
}

TEST_F(MonitorSample, JoinSequencePlacesBodies) {
  const Player& unassigned = at(12).frame.players.at(0);
  EXPECT_NEAR(unassigned.pos_m.x(), 0.0, 0.01);
  EXPECT_NEAR(unassigned.pos_m.y(), -1.0, 0.01);
  EXPECT_NEAR(unassigned.pos_m.z(), 1.48, 0.01);
  const Player* l1 = findPlayer(at(13).frame, Side::Left, 1);
  ASSERT_NE(l1, nullptr);
  EXPECT_NEAR(l1->pos_m.x(), -14.2, 0.01);
  EXPECT_NEAR(l1->pos_m.y(), 9.2, 0.01);
  const Player* beamed = findPlayer(at(14).frame, Side::Left, 1);
  ASSERT_NE(beamed, nullptr);
  EXPECT_NEAR(beamed->pos_m.x(), -1.98, 0.01);
  EXPECT_NEAR(beamed->pos_m.y(), 0.99, 0.01);
  const Player* r3 = findPlayer(at(91).frame, Side::Right, 3);
  ASSERT_NE(r3, nullptr);
  EXPECT_NEAR(r3->pos_m.x(), 14.2, 0.01);
  EXPECT_NEAR(r3->pos_m.y(), 6.8, 0.01);
}

TEST_F(MonitorSample, FinalTorsoPositionsAndHeadings) {
  struct Expect {
    Side side;
    int unum;
    double x, y, z;
  };
  const Expect table[] = {
      {Side::Left, 1, -1.000, -1.000, 0.384}, {Side::Left, 2, -3.967, 0.024, 0.421},
      {Side::Left, 3, -5.975, -1.030, 0.384}, {Side::Right, 1, 3.895, 0.972, 0.384},
      {Side::Right, 2, 3.000, 3.000, 0.400},  {Side::Right, 3, 6.006, -1.034, 0.384},
  };
  const Frame& f = at(299).frame;
  for (const Expect& e : table) {
    const Player* p = findPlayer(f, e.side, e.unum);
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->pos_m.x(), e.x, kMm) << sideName(e.side) << e.unum;
    EXPECT_NEAR(p->pos_m.y(), e.y, kMm) << sideName(e.side) << e.unum;
    EXPECT_NEAR(p->pos_m.z(), e.z, kMm) << sideName(e.side) << e.unum;
    const double headingDeg = p->heading_rad * 180.0 / std::numbers::pi;
    const double facing = e.side == Side::Left ? 0.0 : 180.0;
    EXPECT_LT(std::fabs(std::remainder(headingDeg - facing, 360.0)), 15.0)
        << sideName(e.side) << e.unum << " heading " << headingDeg;
  }
  EXPECT_NEAR(f.ball.pos_m.x(), 1.3950, kMm);
  EXPECT_NEAR(f.ball.pos_m.y(), 0.7973, kMm);
  EXPECT_NEAR(f.ball.pos_m.z(), 0.0403, kMm);
}

TEST_F(MonitorSample, TrainerCommandsShowInTheScene) {
  EXPECT_NEAR(findPlayer(at(130).frame, Side::Right, 1)->pos_m.x(), 1.987, kMm);
  EXPECT_NEAR(findPlayer(at(131).frame, Side::Right, 1)->pos_m.x(), 2.500, kMm);
  EXPECT_NEAR(findPlayer(at(131).frame, Side::Right, 1)->pos_m.y(), 0.972, kMm);
  EXPECT_NEAR(findPlayer(at(191).frame, Side::Left, 1)->pos_m.x(), -1.0, kMm);
  EXPECT_NEAR(findPlayer(at(191).frame, Side::Left, 1)->pos_m.y(), -1.0, kMm);
  const Player* r2 = findPlayer(at(211).frame, Side::Right, 2);
  EXPECT_NEAR(r2->pos_m.x(), 3.0, kMm);
  EXPECT_NEAR(r2->pos_m.y(), 3.0, kMm);
  EXPECT_NEAR(std::fabs(r2->heading_rad), std::numbers::pi, 0.01);
  EXPECT_NEAR(findPlayer(at(251).frame, Side::Right, 1)->pos_m.x(), 3.895, kMm);
  EXPECT_GT(at(170).frame.ball.pos_m.z(), 0.2);  // in flight after (ball (pos 1 0.5 0.3)...)
  EXPECT_NEAR(at(164).frame.ball.pos_m.z(), 0.0418, kMm);
}

TEST_F(MonitorSample, BodyPartsAreWorldPosesOfEveryVisibleMesh) {
  const Player* l1 = findPlayer(at(299).frame, Side::Left, 1);
  ASSERT_NE(l1, nullptr);
  ASSERT_EQ(l1->parts.size(), 23u);
  std::multiset<PartShape> shapes;
  for (const BodyPart& part : l1->parts) {
    shapes.insert(part.shape);
    EXPECT_LT((part.world.translation() - l1->pos_m).norm(), 0.6) << part.mesh;
    EXPECT_TRUE(part.world.matrix().allFinite());
  }
  EXPECT_EQ(shapes.count(PartShape::NaoTorso), 1u);
  EXPECT_EQ(shapes.count(PartShape::NaoHead), 1u);
  EXPECT_EQ(shapes.count(PartShape::NaoUpperArm), 2u);
  EXPECT_EQ(shapes.count(PartShape::NaoLowerArm), 2u);
  EXPECT_EQ(shapes.count(PartShape::NaoThigh), 2u);
  EXPECT_EQ(shapes.count(PartShape::NaoShank), 2u);
  EXPECT_EQ(shapes.count(PartShape::NaoFoot), 2u);
  EXPECT_EQ(shapes.count(PartShape::Cylinder), 1u);  // the neck capsule
  EXPECT_EQ(l1->parts.front().mesh, "models/naobody0.obj");
  EXPECT_TRUE(l1->parts.front().scale.isApprox(Eigen::Vector3d(0.1, 0.1, 0.1), 1e-6));
  // The torso mesh sits inside a wrapper TRF: its world pose is torso * wrapper, which keeps
  // it at the torso position.
  EXPECT_LT((l1->parts.front().world.translation() - l1->pos_m).norm(), 0.05);
}

}  // namespace
}  // namespace scorpius::protocol
