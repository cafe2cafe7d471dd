// PassTypeEngine against the paper's seven rules (section III) and hand-computed centroids.

#include "agent/fuzzy/pass_type_engine.h"

#include <gtest/gtest.h>

#include "fuzzy_test_paths.h"

namespace scorpius::agent {
namespace {

// Centroid with 200 samples over a 2..4 wide range: about 0.01 of discretisation error.
constexpr double kCentroidTol = 0.01;

class PassTypeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<PassTypeEngine> e = PassTypeEngine::load(test::assetPath("fuzzy/pass_type.fll"));
    ASSERT_TRUE(e.ok()) << e.error().message;
    engine_.emplace(std::move(e).value());
  }
  PassTypeDecision at(double x, double free) { return engine_->infer({x, free}); }
  std::optional<PassTypeEngine> engine_;
};

// Ball positions well inside one zone, receiver situations well inside one term.
constexpr double kDanger = -12.0, kSafe = 0.0, kRisk = 12.0;
constexpr double kBad = 0.5, kNormal = 2.5, kGood = 5.0;

TEST_F(PassTypeTest, Rule1DangerAlwaysSecure) {
  for (double free : {kBad, kNormal, kGood}) {
    const PassTypeDecision d = at(kDanger, free);
    EXPECT_EQ(d.type, PassType::Secure) << free;
    EXPECT_NEAR(d.passTypeValue, 0.0, kCentroidTol);
    // Small triangle (0, 0.3, 0.8) fully active: centroid (0 + 0.3 + 0.8) / 3.
    EXPECT_NEAR(d.maxAllowedPassError_m, 1.1 / 3.0, kCentroidTol);
  }
}

TEST_F(PassTypeTest, Rules2To7FollowTheReceiverSituation) {
  for (double x : {kSafe, kRisk}) {
    EXPECT_EQ(at(x, kBad).type, PassType::Secure) << x;
    EXPECT_EQ(at(x, kNormal).type, PassType::Normal) << x;
    EXPECT_EQ(at(x, kGood).type, PassType::Risky) << x;
    EXPECT_NEAR(at(x, kNormal).passTypeValue, 1.0, kCentroidTol);
    EXPECT_NEAR(at(x, kGood).passTypeValue, 2.0, kCentroidTol);
  }
}

TEST_F(PassTypeTest, MaxAllowedPassErrorGrowsTowardsTheOpponentGoal) {
  // Safe & Normal -> Medium (0.3, 0.8, 1.3): centroid 0.8.
  EXPECT_NEAR(at(kSafe, kNormal).maxAllowedPassError_m, 0.8, kCentroidTol);
  // Risk & Normal -> Large trapezoid (0.8, 1.3, 2, 2): ramp area 0.25 at 1.1333, flat area 0.7
  // at 1.65, centroid (0.25 * 1.1333 + 0.7 * 1.65) / 0.95 = 1.514.
  EXPECT_NEAR(at(kRisk, kNormal).maxAllowedPassError_m, 1.514, kCentroidTol);
  EXPECT_LT(at(kDanger, kGood).maxAllowedPassError_m, at(kSafe, kGood).maxAllowedPassError_m);
  EXPECT_LT(at(kSafe, kGood).maxAllowedPassError_m, at(kRisk, kGood).maxAllowedPassError_m);
}

TEST_F(PassTypeTest, HalfDangerHalfSafeWithAFreeReceiverIsNormal) {
  // x = -5: Danger 0.5 and Safe 0.5 (ramps -7..-3); receiver 5 m: Good 1. Rule 1 clips Secure
  // at 0.5 and rule 4 clips Risky at 0.5: mirror images about 1, so the centroid is 1.
  const PassTypeDecision d = at(-5.0, 5.0);
  EXPECT_NEAR(d.passTypeValue, 1.0, kCentroidTol);
  EXPECT_EQ(d.type, PassType::Normal);
}

TEST_F(PassTypeTest, TraceNamesTheFiredRules) {
  FuzzyTrace trace;
  engine_->infer({kRisk, kGood}, &trace);
  ASSERT_EQ(trace.rules.size(), 7U);
  for (std::size_t r = 0; r < 7; ++r) EXPECT_EQ(trace.rules[r].fired, r == 6) << r;
  EXPECT_EQ(trace.outputs[0].name, "PassType");
  EXPECT_EQ(trace.outputs[1].name, "MaxAllowedPassError");
}

TEST_F(PassTypeTest, NamesMatchThePaper) {
  EXPECT_EQ(passTypeName(PassType::Secure), "Secure");
  EXPECT_EQ(passTypeName(PassType::Normal), "Normal");
  EXPECT_EQ(passTypeName(PassType::Risky), "Risky");
  EXPECT_EQ(passTypeFromValue(0.49), PassType::Secure);
  EXPECT_EQ(passTypeFromValue(1.51), PassType::Risky);
}

}  // namespace
}  // namespace scorpius::agent
