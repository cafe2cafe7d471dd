#include "agent/decide/can_shoot_to_position.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "agent/decide/flight_bounds.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kElevationStep_rad = 5.0 * std::numbers::pi / 180.0;
constexpr int kPowerBisections = 14;  // 100 / 2^14: 0.006 power units

struct Blocker {
  double along_m;  // distance from the ball along the path
};

// Opponents standing on the straight path (within their reach of it) stop a ground ball.
std::vector<Blocker> blockersOnPath(const WorldModel& wm, const Eigen::Vector2d& from,
                                    const Eigen::Vector2d& to, const AgentParams& p) {
  std::vector<Blocker> out;
  const Eigen::Vector2d d = to - from;
  const double len = d.norm();
  if (len < 1e-9) return out;
  const Eigen::Vector2d u = d / len;
  for (const auto& o : wm.opponents) {
    const Eigen::Vector2d r = o.pos_m - from;
    const double along = r.dot(u);
    if (along <= 0.0 || along >= len) continue;
    const double lateral = std::abs(u.x() * r.y() - u.y() * r.x());
    if (lateral <= p.players.opponentReach_m) out.push_back({along});
  }
  return out;
}

// Horizontal speed when the ball has covered distance_m; 0 when it stops short.
double speedAt(const ball::Trajectory& ball, double distance_m) {
  const auto t = ball.timeToCover(distance_m);
  if (!t) return 0.0;
  return ball.at(*t).vel_mps.head<2>().norm();
}

bool clearsBlockers(const ball::Trajectory& ball, const std::vector<Blocker>& blockers,
                    const AgentParams& p) {
  for (const auto& b : blockers) {
    const auto t = ball.timeToCover(b.along_m);
    if (!t) return true;  // it stops before the blocker: the power check decides
    if (ball.at(*t).pos_m.z() <= p.players.maxInterceptHeight_m) return false;
  }
  return true;
}

// True when no ball of this elevation whose horizontal launch speed lies in [vxLow, vxHigh]
// clears the blockers (clearsBlockers would refuse each). Z(b) grows with vx, and a flight is
// concave in time: when even the slowest ball is above the ground at every blocker, each
// reaches them all in its first flight, and there none is higher than the fastest. So one
// blocker under which the fastest first flight stays low stops them all. The margins are far
// above the model's rounding and its contact solve (1e-10 m).
bool noLaunchClears(double elev, double vxLow, double vxHigh, const std::vector<Blocker>& blockers,
                    const AgentParams& p) {
  constexpr double kSpeedMargin = 1e-9;  // relative
  constexpr double kHeightMargin_m = 1e-6;
  constexpr double kSureFlight_mps = 0.2;  // phaseOf counts a launch airborne above 0.1 m/s up
  const ball::BallModelParams& bm = p.ballModel;
  const double low = vxLow * (1.0 - kSpeedMargin);
  const double high = vxHigh * (1.0 + kSpeedMargin);
  if (blockers.empty() || elev <= 1e-6 || !(low * std::tan(elev) > kSureFlight_mps)) return false;
  bool oneLow = false;
  for (const auto& b : blockers) {
    if (!(firstFlightHeight(b.along_m, low, elev, bm) > bm.restHeight_m + kHeightMargin_m)) {
      return false;
    }
    oneLow = oneLow || firstFlightHeight(b.along_m, high, elev, bm) <=
                           p.players.maxInterceptHeight_m - kHeightMargin_m;
  }
  return oneLow;
}

// The full-power ball's horizontal launch speed at this elevation.
double fullPowerSpeed(double elev, const AgentParams& p) {
  return p.body.kickSpeedPerPowerAir_mps * p.body.maxKickForce * std::cos(elev);
}

// True when every ball of this elevation with a horizontal launch speed of at most vxHigh,
// launched at most vzHigh upwards, is at or under the intercept height at one blocker b that
// it reaches: in its first flight it is no higher there than the fastest one (Z(b) grows with
// vx), and after it no higher than laterFlightsApex. Only for balls that reach every blocker.
bool lowAtABlocker(double elev, double vxHigh, double vzHigh, const std::vector<Blocker>& blockers,
                   const AgentParams& p) {
  constexpr double kSpeedMargin = 1e-9;  // relative
  constexpr double kHeightMargin_m = 1e-6;
  const double lowest = p.players.maxInterceptHeight_m - kHeightMargin_m;
  const auto later = laterFlightsApex(vzHigh, p.ballModel);
  if (!later || *later > lowest) return false;
  const double high = vxHigh * (1.0 + kSpeedMargin);
  return std::any_of(blockers.begin(), blockers.end(), [&](const Blocker& b) {
    return firstFlightHeight(b.along_m, high, elev, p.ballModel) <= lowest;
  });
}

// The least power from which on every ball of this elevation arrives at `distance` with
// `arrival` left (sureArrivingSpeed as its horizontal launch speed).
double sureArrivingPower(double elev, double distance, double arrival, const AgentParams& p) {
  constexpr double kMargin = 1e-9;  // relative: the launch's own rounding
  const double perPower = p.body.kickSpeedPerPowerAir_mps * std::cos(elev);
  if (!(perPower > 0.0)) return std::numeric_limits<double>::infinity();
  return sureArrivingSpeed(distance, arrival, p.ballModel) / perPower * (1.0 + kMargin);
}

// True when every ball of this elevation that can arrive with `arrival` left and was kicked
// with at most capPower fails the blockers, so that the power search, whose ball
// clearsBlockers would refuse, can be skipped (an exact skip: the same elevations are
// refused). The horizontal speed falls by at least kMin = min(k_air, k_roll) per metre in every
// phase (flight, contacts, rolling), so such a ball leaves with vx >= arrival + kMin d, and
// with at most capPower's. An arriving ball passes every blocker (they stand short of the
// target), so a ball that never rises above the intercept height, or one blocker under which
// every such ball is low, in its first flight or in a later one, refuses them all.
bool noArrivingPowerClears(double elev, double distance, double arrival, double capPower,
                           const std::vector<Blocker>& blockers, const AgentParams& p) {
  constexpr double kSpeedMargin = 1e-9;  // relative
  constexpr double kApexSlack_m = 1e-9;  // rounding of the model's own height
  if (!(arrival > 0.0) || blockers.empty()) return false;
  const ball::BallModelParams& bm = p.ballModel;
  const double speed = p.body.kickSpeedPerPowerAir_mps * capPower;
  const double vxHigh = speed * std::cos(elev);
  const double vzHigh = speed * std::sin(elev);
  if (apexHeight(vzHigh * (1.0 + kSpeedMargin), bm) + kApexSlack_m <=
      p.players.maxInterceptHeight_m) {
    return true;
  }
  const double kMin = std::min(bm.airDecay_per_s, bm.rollingDecay_per_s);
  if (noLaunchClears(elev, arrival + kMin * distance, vxHigh, blockers, p)) return true;
  return lowAtABlocker(elev, vxHigh, vzHigh, blockers, p);
}

// One kick at a fixed direction and elevation, its power varied.
struct Kick {
  const Eigen::Vector2d& ball;
  double dir, elev, distance, arrival;
  const AgentParams& p;

  [[nodiscard]] BallState launch(double power) const {
    return launchedBall(ball, dir, elev, power, p);
  }
  // The arrival speed of this power's ball; `flight` gets its trajectory.
  [[nodiscard]] double speed(double power, std::optional<ball::Trajectory>& flight) const {
    flight.emplace(launch(power), p.ballModel);
    return speedAt(*flight, distance);
  }
};

// The least power on the bisection's grid (kPowerBisections halvings of [0, max]) whose ball
// keeps arrivalSpeed, as the former 14-trajectory bisection found it, in far fewer
// trajectories: regula falsi (Illinois) on the arrival speed first narrows a bracket
// [lower, upper] of powers whose verdicts are known from real trajectories, then the
// bisection runs its own steps unchanged and only asks the model for a midpoint inside the
// bracket. The arrival speed grows with the power, so a midpoint at or above `upper` is
// enough and one at or below `lower` is not, as its own trajectory would have said.
// `flight` gets the trajectory of the returned power. Each time `upper` falls, the search
// asks `refusedUpTo(upper)` whether every arriving ball up to that power (the result is at most
// the grid point at or above it) is refused anyway; then it stops: nullopt, `flight` empty.
template <typename RefusedUpTo>
std::optional<double> bracketedPower(const Kick& kick, std::optional<ball::Trajectory>& flight,
                                     double maxSpeedMargin, RefusedUpTo&& refusedUpTo) {
  constexpr int kMaxFalsiSteps = 8;
  const double maxPower = kick.p.body.maxKickForce;
  const double grid = maxPower / (1 << kPowerBisections);
  double lower = 0.0, upper = maxPower;  // no ball at power 0; enough at max (checked)
  double fLower = -kick.arrival, fUpper = maxSpeedMargin;  // arrival speed minus the wanted
  std::optional<ball::Trajectory> upperFlight = std::exchange(flight, std::nullopt);
  int side = 0;
  for (int i = 0; i < kMaxFalsiSteps && upper - lower > 0.5 * grid; ++i) {
    double x = upper - fUpper * (upper - lower) / (fUpper - fLower);
    if (!(x > lower && x < upper)) x = 0.5 * (lower + upper);
    std::optional<ball::Trajectory> f;
    const double v = kick.speed(x, f);
    const double margin = v - kick.arrival;
    if (v >= kick.arrival) {  // the former bisection's test
      if (refusedUpTo(x)) return std::nullopt;
      upper = x;
      fUpper = margin;
      upperFlight = std::move(f);
      if (side > 0) fLower *= 0.5;  // Illinois: halve the stale end's weight
      side = 1;
    } else {
      lower = x;
      fLower = margin;
      if (side < 0) fUpper *= 0.5;
      side = -1;
    }
  }
  double lo = 0.0, hi = maxPower;  // `upperFlight` stays the trajectory of `upper`
  for (int i = 0; i < kPowerBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    bool isEnough = false;
    if (mid >= upper) {
      isEnough = true;
    } else if (mid > lower) {
      std::optional<ball::Trajectory> f;
      isEnough = kick.speed(mid, f) >= kick.arrival;
      if (isEnough && refusedUpTo(mid)) return std::nullopt;
      if (isEnough) upperFlight = std::move(f);
      (isEnough ? upper : lower) = mid;
    }
    (isEnough ? hi : lo) = mid;
  }
  if (hi == upper) {
    flight = std::move(upperFlight);
  } else {
    flight.emplace(kick.launch(hi), kick.p.ballModel);
  }
  return hi;
}

// Least power (on the bisection's grid) that keeps arrivalSpeed at distance; above max when
// none does. `flight` gets the trajectory of the kick the caller makes: at that power, or at
// max when it is above max. Empty when the elevation cannot clear the blockers at any power
// that arrives (the caller skips it): the ball rises no higher than its first apex.
double powerFor(const Kick& kick, const std::vector<Blocker>& blockers,
                std::optional<ball::Trajectory>& flight) {
  const AgentParams& p = kick.p;
  const double maxPower = p.body.maxKickForce;
  if (kick.elev <= 1e-6) {
    const double v0 = ball::rollingLaunchSpeed(kick.distance, kick.arrival, p.ballModel);
    const double power = powerForSpeed(v0, false, p.body);
    flight.emplace(kick.launch(std::min(power, maxPower)), p.ballModel);
    return power;
  }
  // The search returns the least power on its grid whose ball arrives (the arrival speed
  // grows with the power), so at most the grid point at or above any power known to arrive:
  // refusedUpTo(that power) means no ball the search can return clears the blockers. With
  // sureArrivingPower within MaxKickForce, the full-power ball arrives too, and an elevation
  // no such ball can clear is skipped before any trajectory.
  const double grid = maxPower / (1 << kPowerBisections);
  const auto refusedUpTo = [&](double arriving) {
    const double cap = std::min(maxPower, arriving + grid * (1.0 + 1e-9));
    return noArrivingPowerClears(kick.elev, kick.distance, kick.arrival, cap, blockers, p);
  };
  const double sure = sureArrivingPower(kick.elev, kick.distance, kick.arrival, p);
  if (sure <= maxPower && refusedUpTo(sure)) {
    flight.reset();
    return maxPower;
  }
  const double atMax = kick.speed(maxPower, flight);
  if (atMax < kick.arrival) return maxPower * 2.0;
  // Every power that arrives passes the blockers (they stand short of the target); with an
  // apex at or below the intercept height it passes them low enough to be taken.
  constexpr double kApexSlack_m = 1e-9;  // rounding of the model's own height
  if (!blockers.empty() && kick.arrival > 0.0 &&
      apexHeight(flight->at(0.0).vel_mps.z(), p.ballModel) + kApexSlack_m <=
          p.players.maxInterceptHeight_m) {
    flight.reset();
    return maxPower;
  }
  if (sure > maxPower && refusedUpTo(maxPower)) {
    flight.reset();
    return maxPower;
  }
  // A power the search finds on its way to arrive bounds the result as `sure` does.
  if (const auto power = bracketedPower(kick, flight, atMax - kick.arrival, refusedUpTo)) {
    return *power;
  }
  flight.reset();
  return maxPower;
}

}  // namespace

ShootToPositionTrace canShootToPosition(const WorldModel& wm, const ShotRequest& request,
                                        const AgentParams& p) {
  std::optional<ball::Trajectory> flight;
  return canShootToPosition(wm, request, p, flight);
}

ShootToPositionTrace canShootToPosition(const WorldModel& wm, const ShotRequest& request,
                                        const AgentParams& p,
                                        std::optional<ball::Trajectory>& flightOut) {
  flightOut.reset();
  ShootToPositionTrace out;
  out.target_m = request.target_m;
  if (!wm.ball.known()) {
    out.refusal = Refusal::NoBall;
    return out;
  }
  const Eigen::Vector2d ball = wm.ballPos();
  const Eigen::Vector2d d = request.target_m - ball;
  out.distance_m = d.norm();
  const double dir = std::atan2(d.y(), d.x());
  const auto blockers = blockersOnPath(wm, ball, request.target_m, p);
  bool foundMin = false;
  for (double elev = 0.0; elev <= p.body.maxKickDegree_rad + 1e-9; elev += kElevationStep_rad) {
    const Kick kick{ball, dir, elev, out.distance_m, request.arrivalSpeed_mps, p};
    std::optional<ball::Trajectory> flight;
    double power = p.body.maxKickForce;
    if (request.fullPower) {
      const double vx = fullPowerSpeed(elev, p);
      if (noLaunchClears(elev, vx, vx, blockers, p)) continue;  // as clearsBlockers would
      flight.emplace(kick.launch(power), p.ballModel);
      if (elev == 0.0) flightOut = flight;  // the kick a refused full-power request makes
    } else {
      power = powerFor(kick, blockers, flight);
      if (!flight) continue;  // it cannot clear the blockers
    }
    if (!clearsBlockers(*flight, blockers, p)) continue;
    if (!foundMin) out.minElevation_rad = elev;
    foundMin = true;
    const double arrival = speedAt(*flight, out.distance_m);
    if (power > p.body.maxKickForce || arrival + 1e-9 < request.arrivalSpeed_mps) continue;
    out.ok = true;
    out.refusal = Refusal::Accepted;
    out.elevation_rad = elev;
    out.power = std::max(power, 1.0);  // the server clamps powers below 1 up to 1
    out.launchSpeed_mps = kick.launch(power).vel_mps.norm();
    out.arrivalSpeed_mps = arrival;
    if (out.power == power) {
      flightOut = std::move(flight);
    } else {
      flightOut.reset();
    }
    return out;
  }
  out.refusal = foundMin ? Refusal::TooFar : Refusal::TooSteep;
  if (!foundMin) out.minElevation_rad = p.body.maxKickDegree_rad + kElevationStep_rad;
  if (!request.fullPower) flightOut.reset();
  return out;
}

}  // namespace scorpius::agent
