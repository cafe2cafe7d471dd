#pragma once
// Ball motion model: the paper's "mechanical formulas" (Fig. 1) as pure functions of a state
// and a duration (MuJoCo's mju_ style: no hidden state). Rolling is a closed-form exponential
// decay; flight is closed-form gravity plus linear drag, segment by segment between ground
// contacts. Constants and their sources: /work/shared/reference/ball-physics.md.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "soccer/frame.h"

namespace scorpius::ball {

struct BallModelParams {
  double rollingDecay_per_s = 1.06;  // ball-physics.md §3: measured 1.062-1.063 (derived 1.053)
  double airDecay_per_s = 0.385;     // §1.2: c_lin / m = 0.01 / 0.026 (measured 0.384)
  double restitution = 0.68;         // §3: measured first-bounce e (ball.rsg says 0.8)
  double minBounceSpeed_mps = 0.8;   // ball.rsg min bounce velocity: slower impacts settle
  double impactKeep = 5.0 / 7.0;     // §1.2: horizontal speed kept by a spinless no-slip impact
  double gravity_mps2 = 9.81;        // spark.rb
  double restHeight_m = 0.0403;      // §3: resting centre height (soft-contact sink)
  double stoppedSpeed_mps = 0.01;    // §1.1: treat slower balls as stopped
  double airborneHeight_m = 0.01;    // above restHeight + this, a ball counts as airborne
  bool launchedWithoutSpin = true;   // apply impactKeep at the first contact of a flight
};

enum class BallPhase { Stopped, Rolling, Airborne };

[[nodiscard]] BallPhase phaseOf(const BallState& s, const BallModelParams& p);

// The state after dt_s seconds (dt_s >= 0).
[[nodiscard]] BallState predict(const BallState& s, double dt_s, const BallModelParams& p);

// States at t = 0, step, 2 step, ... up to horizon (inclusive when it falls on a step).
[[nodiscard]] std::vector<BallState> predictPath(const BallState& s, double horizon_s,
                                                 double step_s, const BallModelParams& p);

// Rolling only (ball-physics.md §1.1): v(s) = v0 - k s, s_inf = v0 / k.
[[nodiscard]] double rollingDistance(double speed_mps, double dt_s, const BallModelParams& p);
[[nodiscard]] double rollingStopDistance(double speed_mps, const BallModelParams& p);
// t(d) = -ln(1 - k d / v0) / k; nullopt when d >= v0 / k (the ball never gets there).
[[nodiscard]] std::optional<double> rollingTimeToCover(double distance_m, double speed_mps,
                                                       const BallModelParams& p);
// Launch speed for a rolling ball to arrive at distance d with arrival speed va: v0 = va + k d.
[[nodiscard]] double rollingLaunchSpeed(double distance_m, double arrivalSpeed_mps,
                                        const BallModelParams& p);

// Time until the ball has covered distance_m of horizontal path from s, through flights,
// bounces and rolling; nullopt when it stops short.
[[nodiscard]] std::optional<double> timeToCover(const BallState& s, double distance_m,
                                                const BallModelParams& p);

// Time until the horizontal speed first drops to speed_mps or below (0 if it already has).
[[nodiscard]] double timeUntilSpeedBelow(const BallState& s, double speed_mps,
                                         const BallModelParams& p);

// Where the ball comes to rest (horizontal position, field frame).
[[nodiscard]] Eigen::Vector2d stopPoint(const BallState& s, const BallModelParams& p);

}  // namespace scorpius::ball
