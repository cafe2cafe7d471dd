#pragma once
// Closed-form bounds of a kicked ball's flight (the model of soccer/ball_model.h), for the
// decision makers' exact skips: they let a maker refuse a whole range of kicks without
// solving one trajectory, and they must hold for every ball the model launches (checked
// against the model in tests/agent_world/flight_bounds_test.cpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "soccer/ball_model.h"

namespace scorpius::agent {

// The highest point of a ball launched upwards at vz_mps: its first apex (later flights start
// slower, drag takes from every one). With linear drag, z_max = h0 + vz/k - (g/k^2) ln(1 + k vz/g).
inline double apexHeight(double vz_mps, const ball::BallModelParams& bm) {
  const double k = bm.airDecay_per_s;
  const double g = bm.gravity_mps2;
  return bm.restHeight_m + vz_mps / k - g / (k * k) * std::log1p(k * vz_mps / g);
}

// The first flight's height at horizontal distance b for a horizontal launch speed vx (the
// model's own formulas, ball_model.cpp flyFor, with a = k b / vx and 1 - e^-kt = a):
// Z = h0 + b tan e + (g / k^2) (a + ln(1 - a)). Negative when the flight never gets that far.
// Z grows with vx (dZ/da = -(g / k^2) a / (1 - a) < 0, and a falls with vx).
inline double firstFlightHeight(double b, double vx, double elev, const ball::BallModelParams& bm) {
  const double k = bm.airDecay_per_s;
  const double a = k * b / vx;
  if (!(a < 1.0)) return -1.0;
  return bm.restHeight_m + b * std::tan(elev) + bm.gravity_mps2 / (k * k) * (a + std::log1p(-a));
}

// The highest any flight after the first rises, for a launch at most vzHigh upwards. Drag
// only takes energy, also from the vertical motion alone (d/dt (vz^2 / 2 + g z) = -k vz^2), so
// a flight lands no faster than it left, and each bounce keeps e <= 1 of the impact: every
// later flight leaves at most e vzHigh upwards from the rest height. The margin covers the
// contact solve (1e-10 m) and the rounding; nullopt when e > 1 (no such bound).
inline std::optional<double> laterFlightsApex(double vzHigh, const ball::BallModelParams& bm) {
  constexpr double kImpactMargin = 1e-6;  // relative and in m/s
  if (!(bm.restitution <= 1.0)) return std::nullopt;
  return apexHeight(
      bm.restitution * (std::max(0.0, vzHigh) * (1.0 + kImpactMargin) + kImpactMargin), bm);
}

// A horizontal launch speed from which on every ball arrives at distance_m with at least
// arrival_mps left. The horizontal speed falls by at most kMax = max(k_air, k_roll) per metre
// in flight and rolling (dv/ds = -k), and only the first contact of a spinless ball takes a
// share of it at once (it keeps impactKeep), so at the target it is at least keep vx - kMax d.
// Infinite when no speed is sure to (a contact that keeps nothing).
inline double sureArrivingSpeed(double distance_m, double arrival_mps,
                                const ball::BallModelParams& bm) {
  constexpr double kMargin = 1e-9;  // relative and in m/s, far above the model's rounding
  const double kMax = std::max(bm.airDecay_per_s, bm.rollingDecay_per_s);
  const double keep = bm.launchedWithoutSpin ? std::min(1.0, bm.impactKeep) : 1.0;
  if (!(keep > 0.0)) return std::numeric_limits<double>::infinity();
  return (arrival_mps + kMax * std::max(0.0, distance_m)) / keep * (1.0 + kMargin) + kMargin;
}

}  // namespace scorpius::agent
