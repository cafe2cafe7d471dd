// PositioningEngine: the distance each role keeps to the ball (paper Fig. 9), per section.

#include "agent/fuzzy/positioning_engine.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "fuzzy_test_paths.h"

namespace scorpius::agent {
namespace {

constexpr double kCentroidTol = 0.02;  // 200 samples over 12 m: 0.06 m steps, averaged

class PositioningTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<PositioningEngine> e = PositioningEngine::load(test::assetPath("fuzzy/positioning.fll"));
    ASSERT_TRUE(e.ok()) << e.error().message;
    engine_.emplace(std::move(e).value());
  }
  std::optional<PositioningEngine> engine_;
};

TEST_F(PositioningTest, DistancesPerSectionAndRole) {
  constexpr double kClose = 2.0, kMedium = 5.0, kFar = 8.0;
  struct Row {
    double x;
    std::array<double, 4> want;  // Goalie, Defender, HalfBack, Attacker
  };
  const std::array<Row, 4> rows{{{-12.0, {kMedium, kClose, kMedium, kFar}},
                                 {-4.0, {kFar, kMedium, kClose, kMedium}},
                                 {4.0, {kFar, kFar, kClose, kClose}},
                                 {12.0, {kFar, kFar, kMedium, kClose}}}};
  for (const Row& row : rows) {
    const PositioningDistances d = engine_->infer(row.x);
    for (std::size_t r = 0; r < 4; ++r) {
      EXPECT_NEAR(d.byRole_m[r], row.want[r], kCentroidTol) << row.x << " role " << r;
    }
  }
  EXPECT_NEAR(engine_->infer(-4.0).forRole(Role::HalfBack), kClose, kCentroidTol);
}

TEST_F(PositioningTest, HalfBackCurveIsContinuous) {
  double last = engine_->infer(-15.0).forRole(Role::HalfBack);
  double worst = 0.0;
  for (int i = 1; i <= 3000; ++i) {
    const double d = engine_->infer(-15.0 + 0.01 * i).forRole(Role::HalfBack);
    worst = std::max(worst, std::abs(d - last));
    last = d;
  }
  // The steepest ramp moves 3 m of distance over 3 m of ball: 0.01 per 0.01 m, plus noise.
  EXPECT_LT(worst, 0.05);
}

// The one-role lookup the players use is the four-role lookup's entry for that role, bit for
// bit, over the whole field and past its ends (clamped), and the table's Fig. 9 values.
TEST_F(PositioningTest, OneRoleLookupIsTheAllRolesLookupsEntry) {
  const std::array<Role, 4> roles{Role::Goalie, Role::Defender, Role::HalfBack, Role::Attacker};
  for (int i = 0; i <= 3600; ++i) {
    const double x = -18.0 + 0.01 * i;
    const PositioningDistances all = engine_->lookup(x);
    for (Role r : roles) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(engine_->lookup(x, r)),
                std::bit_cast<std::uint64_t>(all.forRole(r)))
          << x;
    }
  }
  EXPECT_NEAR(engine_->lookup(-12.0, Role::Defender), 2.0, kCentroidTol);  // Sec1: Close
  EXPECT_NEAR(engine_->lookup(12.0, Role::Attacker), 2.0, kCentroidTol);   // Sec4: Close
  EXPECT_NEAR(engine_->lookup(4.0, Role::Goalie), 8.0, kCentroidTol);      // Sec3: Far
}

}  // namespace
}  // namespace scorpius::agent
