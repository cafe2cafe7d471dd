// The tournament statistics against values worked out by hand or from closed forms, and the
// paper's own Table 1 (seed paper, section V) run through them.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "monitor/statistics.h"
#include "monitor/tournament_report.h"
#include "monitor/tournament_summary.h"

namespace scorpius::cli::stats {
namespace {

TEST(Statistics, IncompleteBetaMatchesItsClosedForms) {
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-12);        // I_x(1,1) = x
  EXPECT_NEAR(regularizedIncompleteBeta(2.0, 1.0, 0.3), 0.09, 1e-12);       // x^2
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 3.0, 0.2), 1 - 0.512, 1e-12);  // 1 - (1-x)^3
  EXPECT_NEAR(regularizedIncompleteBeta(7.5, 7.5, 0.5), 0.5, 1e-12);        // symmetry
  EXPECT_NEAR(regularizedIncompleteBeta(2.0, 3.0, 0.9), 0.9963,
              1e-12);  // sum_{j>=2} C(4,j) x^j (1-x)^(4-j)
}

TEST(Statistics, StudentTCdfMatchesTheCauchyAndTwoDegreeForms) {
  EXPECT_NEAR(studentTCdf(0.0, 7), 0.5, 1e-15);
  EXPECT_NEAR(studentTCdf(1.0, 1), 0.75, 1e-12);  // Cauchy: 1/2 + atan(t)/pi
  EXPECT_NEAR(studentTCdf(-3.0, 1), 0.5 + std::atan(-3.0) / M_PI, 1e-12);
  for (double t : {-4.0, -0.7, 0.3, 2.0, 9.0}) {  // dof 2: 1/2 + t / (2 sqrt(2 + t^2))
    EXPECT_NEAR(studentTCdf(t, 2), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-12) << t;
  }
}

TEST(Statistics, TQuantilesMatchThePrintedTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.706204736, 1e-7);
  EXPECT_NEAR(studentTQuantile(0.975, 4), 2.776445105, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 9), 2.262157163, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.975, 99), 1.984216952, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.025, 4), -2.776445105, 1e-8);
  EXPECT_NEAR(studentTQuantile(0.95, 10), 1.812461123, 1e-8);
}

TEST(Statistics, MeanIntervalOfOneToFive) {
  const std::vector<double> x = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(mean(x), 3.0);
  EXPECT_NEAR(sampleStdDev(x), std::sqrt(2.5), 1e-15);
  const MeanInterval ci = meanInterval(x, 0.95);
  EXPECT_EQ(ci.n, 5);
  EXPECT_NEAR(ci.halfWidth, 2.776445105 * std::sqrt(2.5) / std::sqrt(5.0), 1e-8);  // 1.963243
  EXPECT_NEAR(ci.low(), 3.0 - 1.963243, 1e-6);
  const MeanInterval one = meanInterval(std::vector<double>{4.0}, 0.95);
  EXPECT_EQ(one.halfWidth, 0.0);  // no spread to estimate from a single value
}

TEST(Statistics, WilcoxonSignedRankHandCases) {
  // Distinct ranks: {-1, 2, 3, 4}: W- = 1, W+ = 9; P(W+ >= 9) = 2/16 -> two-sided 0.25.
  const SignedRankTest a = wilcoxonSignedRank(std::vector<double>{-1, 2, 3, 4});
  EXPECT_EQ(a.nonZero, 4);
  EXPECT_DOUBLE_EQ(a.wPlus, 9.0);
  EXPECT_DOUBLE_EQ(a.wMinus, 1.0);
  EXPECT_NEAR(a.pTwoSided, 0.25, 1e-15);
  // Eight positive values: only the all-plus pattern is as extreme -> 2 / 2^8.
  EXPECT_NEAR(wilcoxonSignedRank(std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}).pTwoSided,
              2.0 / 256.0, 1e-15);
  // Zeros dropped, ties share mid-ranks: |d| = 1,2,1,3,2 -> ranks 1.5,3.5,1.5,5,3.5; W- = 1.5.
  // Doubled ranks 3,7,3,10,7: sign patterns with doubled W- <= 3 are {}, {3}, {3'}: 3/32 a side.
  const SignedRankTest b = wilcoxonSignedRank(std::vector<double>{1, 2, -1, 3, 0, 2});
  EXPECT_EQ(b.nonZero, 5);
  EXPECT_DOUBLE_EQ(b.wPlus, 13.5);
  EXPECT_DOUBLE_EQ(b.wMinus, 1.5);
  EXPECT_NEAR(b.pTwoSided, 6.0 / 32.0, 1e-15);
  EXPECT_NEAR(wilcoxonSignedRank(std::vector<double>{1, -1}).pTwoSided, 1.0, 1e-15);
  EXPECT_EQ(wilcoxonSignedRank(std::vector<double>{0, 0}).nonZero, 0);
}

TEST(Statistics, OneSampleTTestOfThePapersGoalDifferences) {
  // Table 1: differences 2,3,2,2,1 -> mean 2, sd sqrt(0.5), t = 2 / sqrt(0.1) = 6.3246 (dof 4).
  const TTest t = oneSampleTTest(std::vector<double>{2, 3, 2, 2, 1});
  EXPECT_EQ(t.dof, 4);
  EXPECT_NEAR(t.t, 2.0 / std::sqrt(0.1), 1e-12);
  // dof 4 closed form: F(t) = 1/2 + 3u/4 - u^3/4 with u = t / sqrt(t^2 + 4).
  const double u = t.t / std::sqrt(t.t * t.t + 4.0);
  EXPECT_NEAR(t.pTwoSided, 2.0 * (0.5 - 0.75 * u + 0.25 * u * u * u), 1e-12);  // 0.0032
  EXPECT_EQ(oneSampleTTest(std::vector<double>{1, 1, 1}).pTwoSided, 0.0);      // no spread, mean 1
  EXPECT_EQ(oneSampleTTest(std::vector<double>{0, 0}).pTwoSided, 1.0);
}

TEST(Statistics, ThePapersTable1SummarisedWithOurCode) {
  const TournamentSummary s = summarize(paperTable1());
  EXPECT_EQ(s.matches, 5);
  EXPECT_DOUBLE_EQ(s.goalsFor.mean, 2.6);  // the paper's "Average" row
  EXPECT_DOUBLE_EQ(s.goalsAgainst.mean, 0.6);
  EXPECT_EQ(s.wins, 5);
  // sd of 2,3,3,3,2 and of 0,0,1,1,1 is sqrt(0.3): half width 2.776445 * sqrt(0.3 / 5) = 0.6801.
  EXPECT_NEAR(s.goalsFor.halfWidth, 0.680087, 1e-6);
  EXPECT_NEAR(s.goalsAgainst.halfWidth, 0.680087, 1e-6);
  EXPECT_NEAR(s.goalDifference.halfWidth, 2.776445105 * std::sqrt(0.1), 1e-8);  // 0.877992
  // All five differences positive, |d| = 2,3,2,2,1 -> ranks 3,5,3,3,1: W+ = 15, p = 2/32.
  EXPECT_DOUBLE_EQ(s.wilcoxon.wPlus, 15.0);
  EXPECT_NEAR(s.wilcoxon.pTwoSided, 0.0625, 1e-15);
}

}  // namespace
}  // namespace scorpius::cli::stats
