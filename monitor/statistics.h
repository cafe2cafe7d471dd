#pragma once
// Small-sample statistics for tournament results: Student-t intervals of a mean, the one-sample
// t-test and the Wilcoxon signed-rank test of a paired difference. Pure functions on values, so
// they can be checked against hand-computed numbers.

#include <span>

namespace scorpius::cli::stats {

double mean(std::span<const double> x);
// Sample standard deviation (divisor n - 1); 0 for fewer than two values.
double sampleStdDev(std::span<const double> x);

// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double regularizedIncompleteBeta(double a, double b, double x);
// P(T <= t) for Student's t with `dof` degrees of freedom (dof >= 1).
double studentTCdf(double t, int dof);
// The p-quantile of Student's t (0 < p < 1, dof >= 1).
double studentTQuantile(double p, int dof);

struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  double halfWidth = 0.0;  // 0 when n < 2 (no spread to estimate)
  [[nodiscard]] double low() const { return mean - halfWidth; }
  [[nodiscard]] double high() const { return mean + halfWidth; }
};

// The Student-t confidence interval of the mean at `level` (e.g. 0.95).
MeanInterval meanInterval(std::span<const double> x, double level);

struct TTest {
  int n = 0;
  double t = 0.0;
  int dof = 0;
  double pTwoSided = 1.0;  // 1 when undefined (n < 2, or zero spread with mean 0)
};

// H0: the values' mean is 0 (paired design: x are per-match goal differences).
TTest oneSampleTTest(std::span<const double> x);

struct SignedRankTest {
  int nonZero = 0;  // values left after dropping zeros (Wilcoxon's treatment of zeros)
  double wPlus = 0.0;
  double wMinus = 0.0;
  double pTwoSided = 1.0;  // exact, conditional on the tie pattern of the ranks
};

// Wilcoxon signed-rank test of H0: the values are symmetric about 0. Ties share the mean of
// their ranks; the p-value is the exact permutation probability over all 2^n sign patterns.
SignedRankTest wilcoxonSignedRank(std::span<const double> x);

}  // namespace scorpius::cli::stats
