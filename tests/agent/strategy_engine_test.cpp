// StrategyEngine: the paper's four rules (section IV, Fig. 8), switching as the ball crosses
// the sections, and ball ownership (section IV.B) shifting the strategy.

#include "agent/fuzzy/strategy_engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzzy_test_paths.h"

namespace scorpius::agent {
namespace {

constexpr double kCentroidTol = 0.01;

class StrategyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<StrategyEngine> e = StrategyEngine::load(test::assetPath("fuzzy/strategy.fll"));
    ASSERT_TRUE(e.ok()) << e.error().message;
    engine_.emplace(std::move(e).value());
  }
  std::optional<StrategyEngine> engine_;
};

TEST_F(StrategyTest, EachSectionGivesItsRulesStrategy) {
  const std::array<double, 4> centres{-12.0, -4.0, 4.0, 12.0};  // Sec1..Sec4
  for (std::size_t k = 0; k < 4; ++k) {
    const StrategyDecision d = engine_->infer(centres[k], BallOwnership::Unknown);
    EXPECT_EQ(d.strategy, static_cast<Strategy>(k)) << centres[k];
    EXPECT_NEAR(d.value, static_cast<double>(k), kCentroidTol);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(d.memberships[j], j == k ? 1.0 : 0.0);
  }
  EXPECT_EQ(engine_->infer(-12.0, BallOwnership::Unknown).strategy, Strategy::Danger);
}

TEST_F(StrategyTest, SwitchesExactlyAtTheSectionBoundaries) {
  std::vector<double> switches;
  Strategy last = engine_->infer(-15.0, BallOwnership::Unknown).strategy;
  EXPECT_EQ(last, Strategy::Danger);
  for (int i = 1; i <= 3000; ++i) {
    const double x = -15.0 + 0.01 * i;
    const Strategy s = engine_->infer(x, BallOwnership::Unknown).strategy;
    ASSERT_GE(static_cast<int>(s), static_cast<int>(last)) << "strategy went back at " << x;
    if (s != last) switches.push_back(x);
    last = s;
  }
  ASSERT_EQ(switches.size(), 3U);
  EXPECT_NEAR(switches[0], -7.5, 0.05);
  EXPECT_NEAR(switches[1], 0.0, 0.05);
  EXPECT_NEAR(switches[2], 7.5, 0.05);
  EXPECT_EQ(last, Strategy::GoodToGoal);
}

// The trace's fired rules come from the lookup's memberships without an inference: at the
// Sec1/Sec2 boundary (Fig. 8b ramps from -9 to -6) the first two rules fire at 0.5 each, deep
// in Sec3 only the Attack rule fires, and they agree with fuzzylite's own activations.
TEST_F(StrategyTest, FiredRulesFromTheLookupMatchFuzzylitesActivations) {
  const std::vector<std::string> boundary =
      engine_->firedRules(engine_->lookup(-7.5, BallOwnership::Unknown));
  ASSERT_EQ(boundary.size(), 2u);
  EXPECT_EQ(boundary[0], "if BallPosition is Sec1 then Strategy is Danger @0.50");
  EXPECT_EQ(boundary[1], "if BallPosition is Sec2 then Strategy is Careful @0.50");
  const std::vector<std::string> attack =
      engine_->firedRules(engine_->lookup(4.0, BallOwnership::Unknown));
  ASSERT_EQ(attack.size(), 1u);
  EXPECT_EQ(attack[0], "if BallPosition is Sec3 then Strategy is Attack @1.00");
  for (double x : {-13.0, -8.2, -1.0, 0.7, 8.0}) {
    FuzzyTrace trace;
    engine_->infer(x, BallOwnership::Unknown, &trace);
    const auto fired = engine_->firedRules(engine_->lookup(x, BallOwnership::Unknown));
    std::size_t expected = 0;
    for (const FuzzyRuleTrace& r : trace.rules) expected += r.activation > 0.005 ? 1 : 0;
    EXPECT_GE(fired.size(), expected) << x;
    for (const FuzzyRuleTrace& r : trace.rules) {
      if (r.activation <= 0.005) continue;
      const auto hit = std::find_if(fired.begin(), fired.end(),
                                    [&](const std::string& f) { return f.rfind(r.text, 0) == 0; });
      ASSERT_NE(hit, fired.end()) << x << ": " << r.text;
      EXPECT_NEAR(std::stod(hit->substr(hit->find('@') + 1)), r.activation, 0.02) << x;
    }
  }
}

// The degree after '@' is printf's "%.2f" of the rule's membership (firedRules writes it
// without printf): every fired rule over the field, ramps and ties at x.xx5 included.
TEST_F(StrategyTest, FiredRuleDegreesArePrintfsTwoDecimals) {
  const std::array<std::string, 4> terms{"Danger", "Careful", "Attack", "GoodToGoal"};
  std::size_t checked = 0, partial = 0;
  for (int k = 0; k <= 6400; ++k) {
    const double x = -16.0 + 32.0 * k / 6400.0;
    for (BallOwnership o : {BallOwnership::Unknown, BallOwnership::Ours, BallOwnership::Theirs}) {
      const StrategyDecision d = engine_->lookup(x, o);
      for (const std::string& f : engine_->firedRules(d)) {
        const std::size_t at = f.rfind(" @");
        ASSERT_NE(at, std::string::npos) << f;
        const std::size_t is = f.rfind("is ", at);
        const auto term = std::find(terms.begin(), terms.end(), f.substr(is + 3, at - is - 3));
        ASSERT_NE(term, terms.end()) << f;
        const double degree = d.memberships[static_cast<std::size_t>(term - terms.begin())];
        char want[32];
        std::snprintf(want, sizeof want, "%.2f", degree);
        EXPECT_EQ(f.substr(at + 2), want) << f << " at x = " << x;
        ++checked;
        partial += degree < 1.0;
      }
    }
  }
  EXPECT_GT(checked, 19200U);  // at least one rule fires everywhere
  EXPECT_GT(partial, 1000U);   // and the ramps' fractional degrees are among them
}

TEST_F(StrategyTest, AtABoundaryBothNeighboursHalfActive) {
  const StrategyDecision d = engine_->infer(-7.5, BallOwnership::Unknown);
  EXPECT_NEAR(d.memberships[0], 0.5, 1e-12);
  EXPECT_NEAR(d.memberships[1], 0.5, 1e-12);
  EXPECT_NEAR(d.value, 0.5, kCentroidTol);
}

TEST_F(StrategyTest, OwnershipShiftsTheStrategy) {
  EXPECT_EQ(static_cast<int>(BallOwnership::Ours), 1);
  EXPECT_EQ(static_cast<int>(BallOwnership::Theirs), 0);
  EXPECT_EQ(static_cast<int>(BallOwnership::Unknown), -1);
  // x = -6 is in Sec2; their ball (-3 m) is seen at -9: fully Sec1, Danger.
  EXPECT_EQ(engine_->infer(-6.0, BallOwnership::Unknown).strategy, Strategy::Careful);
  EXPECT_EQ(engine_->infer(-6.0, BallOwnership::Theirs).strategy, Strategy::Danger);
  EXPECT_EQ(engine_->infer(-6.0, BallOwnership::Ours).strategy, Strategy::Careful);
  // x = 6.5: Sec3; our ball (+2 m) is seen at 8.5: Sec4 (8.5 - 6) / 3 = 0.833, GoodToGoal.
  EXPECT_EQ(engine_->infer(6.5, BallOwnership::Unknown).strategy, Strategy::Attack);
  const StrategyDecision ours = engine_->infer(6.5, BallOwnership::Ours);
  EXPECT_EQ(ours.strategy, Strategy::GoodToGoal);
  EXPECT_DOUBLE_EQ(ours.shiftedBallX_m, 8.5);
  EXPECT_NEAR(ours.memberships[3], 2.5 / 3.0, 1e-12);
  // For every ball position: theirs <= unknown <= ours.
  for (double x = -15.0; x <= 15.0; x += 0.25) {
    const double theirs = engine_->infer(x, BallOwnership::Theirs).value;
    const double unknown = engine_->infer(x, BallOwnership::Unknown).value;
    const double oursV = engine_->infer(x, BallOwnership::Ours).value;
    EXPECT_LE(theirs, unknown + 1e-9) << x;
    EXPECT_LE(unknown, oursV + 1e-9) << x;
  }
}

TEST_F(StrategyTest, LookupAgreesWithInference) {
  for (double x = -15.0; x <= 15.0; x += 0.37) {
    const StrategyDecision a = engine_->infer(x, BallOwnership::Ours);
    const StrategyDecision b = engine_->lookup(x, BallOwnership::Ours);
    EXPECT_NEAR(a.value, b.value, 0.01) << x;
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(a.memberships[k], b.memberships[k], 1e-9);
  }
}

}  // namespace
}  // namespace scorpius::agent
