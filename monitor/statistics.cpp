#include "monitor/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace scorpius::cli::stats {
namespace {

// Continued fraction of I_x(a, b) by the modified Lentz method (valid for x < (a+1)/(a+b+2)).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  d = std::abs(d) < kTiny ? kTiny : d;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 10000; ++m) {
    const double md = m;
    const double even = md * (b - md) * x / ((a + 2 * md - 1) * (a + 2 * md));
    const double odd = -(a + md) * (a + b + md) * x / ((a + 2 * md) * (a + 2 * md + 1));
    for (double num : {even, odd}) {
      d = 1.0 + num * d;
      d = std::abs(d) < kTiny ? kTiny : d;
      c = 1.0 + num / c;
      c = std::abs(c) < kTiny ? kTiny : c;
      d = 1.0 / d;
      f *= c * d;
      if (num == odd && std::abs(c * d - 1.0) < kEps) return f;
    }
  }
  return f;
}

}  // namespace

double mean(std::span<const double> x) {
  if (x.empty()) return 0.0;
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double sampleStdDev(std::span<const double> x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double regularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double logFront =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  // The fraction converges fast only below the mean; above it use I_x(a,b) = 1 - I_1-x(b,a).
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return std::exp(logFront) * betaContinuedFraction(a, b, x) / a;
  }
  return 1.0 - std::exp(logFront) * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, int dof) {
  const double v = dof;
  const double tail = 0.5 * regularizedIncompleteBeta(v / 2.0, 0.5, v / (v + t * t));
  return t > 0.0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, int dof) {
  if (p == 0.5) return 0.0;
  // Bracket, then bisect: the cdf is monotone, and 200 halvings reach double precision.
  double lo = -1.0;
  double hi = 1.0;
  while (studentTCdf(lo, dof) > p) lo *= 2.0;
  while (studentTCdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval meanInterval(std::span<const double> x, double level) {
  MeanInterval ci;
  ci.n = static_cast<int>(x.size());
  ci.mean = mean(x);
  if (ci.n < 2) return ci;
  const double q = studentTQuantile(0.5 + level / 2.0, ci.n - 1);
  ci.halfWidth = q * sampleStdDev(x) / std::sqrt(static_cast<double>(ci.n));
  return ci;
}

TTest oneSampleTTest(std::span<const double> x) {
  TTest r;
  r.n = static_cast<int>(x.size());
  if (r.n < 2) return r;
  r.dof = r.n - 1;
  const double m = mean(x);
  const double se = sampleStdDev(x) / std::sqrt(static_cast<double>(r.n));
  if (se == 0.0) {
    // Every value the same: no spread, so any non-zero mean is certain and zero is no evidence.
    r.t = m == 0.0 ? 0.0 : std::copysign(INFINITY, m);
    r.pTwoSided = m == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.t = m / se;
  r.pTwoSided = std::min(1.0, 2.0 * studentTCdf(-std::abs(r.t), r.dof));
  return r;
}

namespace {

// Twice the mid-ranks of |x| (ties share the mean of their ranks): always whole numbers.
std::vector<int> doubledRanks(const std::vector<double>& magnitudes) {
  std::vector<std::size_t> order(magnitudes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return magnitudes[a] < magnitudes[b]; });
  std::vector<int> ranks(magnitudes.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && magnitudes[order[j + 1]] == magnitudes[order[i]]) ++j;
    const int doubled = static_cast<int>(i + 1 + j + 1);  // (first rank + last rank)
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = doubled;
    i = j + 1;
  }
  return ranks;
}

}  // namespace

SignedRankTest wilcoxonSignedRank(std::span<const double> x) {
  SignedRankTest r;
  std::vector<double> magnitudes;
  std::vector<bool> positive;
  for (double v : x) {
    if (v == 0.0) continue;
    magnitudes.push_back(std::abs(v));
    positive.push_back(v > 0.0);
  }
  r.nonZero = static_cast<int>(magnitudes.size());
  if (r.nonZero == 0) return r;
  const std::vector<int> ranks = doubledRanks(magnitudes);
  int total = 0;
  int plus = 0;
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    total += ranks[i];
    if (positive[i]) plus += ranks[i];
  }
  r.wPlus = plus / 2.0;
  r.wMinus = (total - plus) / 2.0;
  // Under H0 each rank's sign is a fair coin: the distribution of the doubled W+ by convolution.
  std::vector<double> dist(static_cast<std::size_t>(total) + 1, 0.0);
  dist[0] = 1.0;
  int reach = 0;
  for (int rank : ranks) {
    reach += rank;
    for (int s = reach; s >= 0; --s) {
      const double with = s >= rank ? dist[static_cast<std::size_t>(s - rank)] : 0.0;
      dist[static_cast<std::size_t>(s)] = 0.5 * (dist[static_cast<std::size_t>(s)] + with);
    }
  }
  double below = 0.0;
  double above = 0.0;
  for (int s = 0; s <= total; ++s) {
    if (s <= plus) below += dist[static_cast<std::size_t>(s)];
    if (s >= plus) above += dist[static_cast<std::size_t>(s)];
  }
  r.pTwoSided = std::min(1.0, 2.0 * std::min(below, above));
  return r;
}

}  // namespace scorpius::cli::stats
