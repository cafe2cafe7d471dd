// Strategic areas shift smoothly with the strategy and the ball; strategic positions keep
// the role's distance to the ball; team/field frame mirroring.

#include "agent/strategy/strategic_area.h"

#include <gtest/gtest.h>

#include <random>

#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"
#include "agent/strategy/positioning.h"
#include "agent/strategy/team_frame.h"
#include "fuzzy_test_paths.h"

namespace scorpius::agent {
namespace {

Formation load442() {
  Result<Formation> f = loadFormation(test::assetPath("formations/4_4_2.json"));
  EXPECT_TRUE(f.ok()) << f.error().message;
  return f.ok() ? f.value() : Formation{};
}

TEST(StrategicArea, CarefulWithCentredBallIsTheFormationArea) {
  const Formation f = load442();
  for (std::uint8_t u = 1; u <= 11; ++u) {
    const ShiftedArea a = strategicArea(f, u, 1.0, Eigen::Vector2d::Zero());
    EXPECT_EQ(a.area.min_m, f.slot(u).area.min_m) << int(u);
    EXPECT_EQ(a.home_m, f.slot(u).home_m) << int(u);
  }
}

TEST(StrategicArea, DangerPullsBackGoodToGoalPushesUp) {
  const Formation f = load442();
  const Eigen::Vector2d ball(0.0, 0.0);
  // Half back 7 (home -2, 2; shifts -4 / 0 / 4 / 6 m).
  EXPECT_DOUBLE_EQ(strategicArea(f, 7, 0.0, ball).home_m.x(), -6.0);
  EXPECT_DOUBLE_EQ(strategicArea(f, 7, 3.0, ball).home_m.x(), 4.0);
  EXPECT_DOUBLE_EQ(strategicArea(f, 7, 2.5, ball).home_m.x(), 3.0);  // half Attack/GoodToGoal
  // Memberships give the weighted shift.
  EXPECT_DOUBLE_EQ(strategicArea(f, 7, std::array<double, 4>{0, 0.5, 0.5, 0}, ball).home_m.x(),
                   0.0);
  // Defender 3 (area x in [-14, -6], Danger shift -3 m) would start at -17: the area stops at
  // the goal line, so it moves back only 1 m.
  const ShiftedArea back = strategicArea(f, 3, 0.0, ball);
  EXPECT_DOUBLE_EQ(back.area.min_m.x(), -15.0);
  EXPECT_DOUBLE_EQ(back.home_m.x(), -11.0);
  EXPECT_DOUBLE_EQ(strategicArea(f, 3, 3.0, ball).home_m.x(), -5.0);
  // The ball's y pulls areas sideways: half backs follow 0.4 of it.
  EXPECT_DOUBLE_EQ(strategicArea(f, 7, 1.0, Eigen::Vector2d(0.0, -5.0)).home_m.y(), 0.0);
}

TEST(StrategicArea, SmallStrategyChangeGivesSmallMove) {
  const Formation f = load442();
  const Eigen::Vector2d ball(3.0, -4.0);
  for (std::uint8_t u = 1; u <= 11; ++u) {
    Eigen::Vector2d last = strategicArea(f, u, 0.0, ball).home_m;
    for (int i = 1; i <= 3000; ++i) {
      const Eigen::Vector2d now = strategicArea(f, u, i * 0.001, ball).home_m;
      // The largest shift step is 4 m per strategy unit: 0.004 m per 0.001.
      ASSERT_LE((now - last).norm(), 0.004 + 1e-12) << int(u) << " at " << i * 0.001;
      last = now;
    }
  }
}

TEST(StrategicArea, AreasAndPositionsStayInsideTheFieldEverywhere) {
  const Formation f = load442();
  const FieldRect field{{-15.0, -10.0}, {15.0, 10.0}};
  std::mt19937 rng(42U);
  for (int p = 0; p < 2000; ++p) {
    const Eigen::Vector2d ball(-15.0 + 30.0 * std::generate_canonical<double, 53>(rng),
                               -10.0 + 20.0 * std::generate_canonical<double, 53>(rng));
    const double s = 3.0 * std::generate_canonical<double, 53>(rng);
    for (std::uint8_t u = 1; u <= 11; ++u) {
      const ShiftedArea a = strategicArea(f, u, s, ball);
      ASSERT_TRUE(field.contains(a.area.min_m) && field.contains(a.area.max_m)) << int(u);
      ASSERT_TRUE(a.area.contains(a.home_m));
      PositioningDistances d;
      d.byRole_m = {2.0, 5.0, 3.0, 8.0};
      ASSERT_TRUE(a.area.contains(strategicPosition(f, u, s, ball, d)));
    }
  }
}

TEST(StrategicPosition, KeepsTheDistanceOnTheLineToHome) {
  const FieldRect big{{-15.0, -10.0}, {15.0, 10.0}};
  const Eigen::Vector2d home(0.0, 0.0);
  EXPECT_TRUE(strategicPosition(big, home, {10.0, 0.0}, 4.0).isApprox(Eigen::Vector2d(6, 0)));
  EXPECT_EQ(strategicPosition(big, home, {2.0, 0.0}, 4.0), home);  // ball closer than 4 m
  const FieldRect small{{-5.0, -5.0}, {5.0, 5.0}};
  EXPECT_TRUE(strategicPosition(small, home, {14.0, 0.0}, 2.0).isApprox(Eigen::Vector2d(5, 0)));
  EXPECT_EQ(strategicPosition(small, home, {std::nan(""), 0.0}, 2.0), home);
}

TEST(StrategicPosition, WholeChainMovesContinuouslyWithTheBall) {
  Result<StrategyEngine> s = StrategyEngine::load(test::assetPath("fuzzy/strategy.fll"));
  Result<PositioningEngine> p = PositioningEngine::load(test::assetPath("fuzzy/positioning.fll"));
  ASSERT_TRUE(s.ok() && p.ok());
  const Formation f = load442();
  std::array<Eigen::Vector2d, 11> last{};
  double worst = 0.0;
  for (int i = 0; i <= 3000; ++i) {
    const Eigen::Vector2d ball(-15.0 + 0.01 * i, 2.0);
    const StrategyDecision sd = s->lookup(ball.x(), BallOwnership::Ours);
    const PositioningDistances d = p->lookup(ball.x());
    for (std::uint8_t u = 1; u <= 11; ++u) {
      const Eigen::Vector2d pos = strategicPosition(f, u, sd.value, ball, d);
      if (i > 0) worst = std::max(worst, (pos - last[u - 1]).norm());
      last[u - 1] = pos;
    }
  }
  EXPECT_LT(worst, 0.1) << "a 1 cm ball move must not move any player by 10 cm";
}

TEST(TeamFrame, RightTeamIsTurnedByHalfATurn) {
  const Eigen::Vector2d p(-10.0, 3.0);
  EXPECT_EQ(toFieldFrame(Side::Left, p), p);
  EXPECT_EQ(toFieldFrame(Side::Right, p), Eigen::Vector2d(10.0, -3.0));
  EXPECT_EQ(toTeamFrame(Side::Right, toFieldFrame(Side::Right, p)), p);
  const FieldRect r{{-14.0, 2.0}, {-6.0, 10.0}};
  const FieldRect m = toFieldFrame(Side::Right, r);
  EXPECT_EQ(m.min_m, Eigen::Vector2d(6.0, -10.0));
  EXPECT_EQ(m.max_m, Eigen::Vector2d(14.0, -2.0));
  EXPECT_TRUE(m.contains(toFieldFrame(Side::Right, r.centre())));
}

}  // namespace
}  // namespace scorpius::agent
