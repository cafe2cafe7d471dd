// elevationForHeight (agent/decide/shoot_to_goal.h) solves the kick elevation on the ball
// model's closed-form first flight. Checked here against the ball model itself (ball_model.h,
// the free functions every other maker uses): a fine upward scan of the elevation, refined by
// bisection inside the bracket it finds, over seeded random shots with different kick speeds
// (team profiles) and MaxKickDegree. Also against the former 0.5-degree scan it replaces.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "agent/decide/shoot_to_goal.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"

namespace scorpius::agent {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Arrival {
  double z = -1.0;      // ball centre height at the line; -1 when it never gets there
  bool direct = false;  // still on its first flight there (no contact before the line)
};

// The ball model's answer for a full-power kick at elevation e. A contact changes the
// horizontal speed (5/7 at the first, then rolling decay), so a first flight is one whose
// horizontal speed at the line is still the drag-only v cos(e) exp(-k t).
Arrival arrive(const Eigen::Vector2d& ball, const Eigen::Vector2d& target, double e,
               const AgentParams& p) {
  const Eigen::Vector2d d = target - ball;
  const BallState s = launchedBall(ball, std::atan2(d.y(), d.x()), e, p.body.maxKickForce, p);
  const auto t = ball::timeToCover(s, d.norm(), p.ballModel);
  if (!t) return {};
  const BallState at = ball::predict(s, *t, p.ballModel);
  const double vh0 = s.vel_mps.head<2>().norm();
  const double drag = vh0 * std::exp(-p.ballModel.airDecay_per_s * *t);
  return {at.pos_m.z(), std::abs(at.vel_mps.head<2>().norm() - drag) < 1e-9 * vh0};
}

// Reference: the lowest elevation on a fine grid whose first flight is at or above height at
// the line, then bisection on the model between it and the grid point before it.
std::optional<double> fineScan(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                               double height, const AgentParams& p) {
  const double step = 0.02 * kDeg;
  const auto hits = [&](double e) {
    const Arrival a = arrive(ball, target, e, p);
    return a.direct && a.z >= height;
  };
  for (int i = 1; i * step <= p.body.maxKickDegree_rad + 1e-12; ++i) {
    if (!hits(i * step)) continue;
    double lo = (i - 1) * step, hi = i * step;
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      (hits(mid) ? hi : lo) = mid;
    }
    return hi;
  }
  return std::nullopt;
}

// The former search (session 3): 0.5-degree upward scan of the whole model, interpolated.
std::optional<double> formerScan(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                 double height, const AgentParams& p) {
  const double step = 0.5 * kDeg;
  double prevE = 0.0, prevZ = arrive(ball, target, 0.0, p).z;
  for (double e = step; e <= p.body.maxKickDegree_rad + 1e-9; e += step) {
    const double z = arrive(ball, target, e, p).z;
    if (z >= height && prevZ < height && prevZ >= 0.0) {
      return prevE + (e - prevE) * (height - prevZ) / (z - prevZ);
    }
    prevE = e;
    prevZ = z;
  }
  return std::nullopt;
}

// The highest first-flight height at the line on the grid: near it, a 0.02-degree grid can
// step over a crossing pair, so existence is compared only away from it.
double apexHeight(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                  const AgentParams& p) {
  double best = -1.0;
  for (double e = 0.0; e <= p.body.maxKickDegree_rad; e += 0.05 * kDeg) {
    const Arrival a = arrive(ball, target, e, p);
    if (a.direct) best = std::max(best, a.z);
  }
  return best;
}

TEST(ElevationSearch, FindsTheFineScansElevationAndRefusesTheSameShots) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> x(-5.0, 14.8), y(-9.0, 9.0), ty(-0.6, 0.6);
  std::uniform_real_distribution<double> h(0.1, 3.0);
  const double speeds[] = {0.172, 0.14, 0.2};  // air kick speed per power: default and profiles
  const double maxDeg[] = {45.0, 30.0, 55.0};
  int found = 0, refused = 0, nearApex = 0;
  for (int c = 0; c < 90; ++c) {
    AgentParams p;
    p.body.kickSpeedPerPowerAir_mps = speeds[c % 3];
    p.body.maxKickDegree_rad = maxDeg[(c / 3) % 3] * kDeg;
    const Eigen::Vector2d ball{x(rng), y(rng)}, target{15.0, ty(rng)};
    const double height = c % 5 == 0 ? 0.45 : c % 5 == 1 ? 0.65 : h(rng);
    const auto got = elevationForHeight(ball, target, height, p);
    const auto want = fineScan(ball, target, height, p);
    if (got.has_value() != want.has_value()) {
      // Only a grazing apex may differ: the ball tops out within 1 mm of the wanted height.
      EXPECT_NEAR(apexHeight(ball, target, p), height, 1e-3) << "case " << c;
      ++nearApex;
      continue;
    }
    if (!got) {
      ++refused;
      continue;
    }
    ++found;
    EXPECT_NEAR(*got, *want, 1e-8) << "case " << c << " from " << ball.transpose();
    EXPECT_NEAR(arrive(ball, target, *got, p).z, height, 1e-6) << "case " << c;
  }
  // The constructed cases exercise both answers.
  EXPECT_GT(found, 25);
  EXPECT_GT(refused, 15);
  EXPECT_LE(nearApex, 2);
}

TEST(ElevationSearch, AgreesWithTheFormerScanOnFirstFlightsAndLeavesOutBounces) {
  const AgentParams p;
  int same = 0, bounced = 0;
  for (double d = 2.0; d <= 20.0; d += 0.5) {
    for (const double height : {0.45, 0.65}) {
      const Eigen::Vector2d ball{15.0 - d, 1.0}, target{15.0, 0.5};
      const auto got = elevationForHeight(ball, target, height, p);
      const auto former = formerScan(ball, target, height, p);
      if (!former) {
        EXPECT_FALSE(got.has_value()) << d;
        continue;
      }
      if (arrive(ball, target, *former, p).direct) {
        // Linear interpolation over 0.5 degrees: within 0.05 degrees of the exact root.
        ASSERT_TRUE(got.has_value()) << d;
        EXPECT_NEAR(*got, *former, 0.05 * kDeg) << d;
        ++same;
      } else {
        // The scan met a later flight first (the ball bounced short of the line). The search
        // answers with the first flight's elevation, higher, or with none.
        if (got) {
          EXPECT_GT(*got, *former) << d;
        }
        ++bounced;
      }
    }
  }
  EXPECT_GT(same, 30);
  EXPECT_GT(bounced, 0);  // from about 13 m out the former scan did meet bounces
}

}  // namespace
}  // namespace scorpius::agent
