#include "soccer/ball_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "soccer/ball_trajectory.h"

namespace scorpius::ball {
namespace {

// A flight ends at a ground contact; balls settle after a handful of bounces (e = 0.68 takes
// a 5 m/s impact below the 0.8 m/s bounce threshold in 5 contacts), so this cap is never the
// reason a prediction ends in practice.
constexpr int kMaxContacts = Trajectory::kMaxContacts;

double horizontalSpeed(const BallState& s) {
  return s.vel_mps.head<2>().norm();
}

BallState rollFor(const BallState& s, double t, const BallModelParams& p) {
  const double k = p.rollingDecay_per_s;
  const double decay = std::exp(-k * t);
  BallState out = s;
  out.pos_m.head<2>() += s.vel_mps.head<2>() * ((1.0 - decay) / k);
  out.pos_m.z() = p.restHeight_m;
  out.vel_mps.head<2>() = s.vel_mps.head<2>() * decay;
  out.vel_mps.z() = 0.0;
  return out;
}

BallState flyFor(const BallState& s, double t, const BallModelParams& p) {
  const double k = p.airDecay_per_s;
  const double decay = std::exp(-k * t);
  const double terminal = p.gravity_mps2 / k;  // |v_z| that drag and gravity balance
  BallState out = s;
  out.pos_m.head<2>() += s.vel_mps.head<2>() * ((1.0 - decay) / k);
  out.vel_mps.head<2>() = s.vel_mps.head<2>() * decay;
  out.pos_m.z() += (s.vel_mps.z() + terminal) * (1.0 - decay) / k - terminal * t;
  out.vel_mps.z() = (s.vel_mps.z() + terminal) * decay - terminal;
  return out;
}

// Time until the centre comes down to restHeight. z(t) is concave after the apex, so Newton
// started after the apex converges monotonically from the right.
double contactTime(const BallState& s, const BallModelParams& p) {
  const double h = p.restHeight_m;
  const double z0 = s.pos_m.z();
  const double vz0 = s.vel_mps.z();
  if (z0 <= h && vz0 <= 0.0) return 0.0;
  const double g = p.gravity_mps2;
  const double k = p.airDecay_per_s;
  const double drop = std::max(0.0, z0 - h);
  double t = (vz0 + std::sqrt(vz0 * vz0 + 2.0 * g * drop)) / g;  // drag-free estimate
  const double apex = vz0 > 0.0 ? std::log(1.0 + k * vz0 / g) / k : 0.0;
  t = std::max(t, apex + 1e-6);
  // flyFor's vertical motion alone (its own expressions, so the same doubles): the Newton
  // steps never need the horizontal one.
  const double terminal = g / k;
  for (int i = 0; i < 12; ++i) {  // quadratic convergence: 3-5 steps reach 1e-10 m
    const double decay = std::exp(-k * t);
    const double z = z0 + ((vz0 + terminal) * (1.0 - decay) / k - terminal * t);
    const double vz = (vz0 + terminal) * decay - terminal;
    const double f = z - h;
    if (std::abs(f) < 1e-10 || vz >= 0.0) break;
    t -= f / vz;
  }
  return std::max(0.0, t);
}

BallState bounce(const BallState& atContact, bool firstContact, const BallModelParams& p) {
  BallState out = atContact;
  out.pos_m.z() = p.restHeight_m;
  const double impact = -atContact.vel_mps.z();
  out.vel_mps.z() = impact > p.minBounceSpeed_mps ? p.restitution * impact : 0.0;
  // A spinless ball loses 2/7 of its horizontal speed to spin-up at its first no-slip contact;
  // afterwards it spins with its speed and keeps it (ball-physics.md §1.2).
  if (firstContact && p.launchedWithoutSpin) out.vel_mps.head<2>() *= p.impactKeep;
  return out;
}

// Visits the ballistic segments of a trajectory: each call of `flight(start, duration)` is one
// flight that ends in a contact; the final call of `roll(start)` is the rolling remainder.
// Either returns true to stop early.
template <typename Flight, typename Roll>
void walkSegments(const BallState& s, const BallModelParams& p, Flight&& flight, Roll&& roll) {
  BallState cur = s;
  bool first = true;
  for (int i = 0; i < kMaxContacts && phaseOf(cur, p) == BallPhase::Airborne; ++i) {
    const double tc = contactTime(cur, p);
    if (flight(cur, tc)) return;
    cur = bounce(flyFor(cur, tc, p), first, p);
    first = false;
  }
  cur.pos_m.z() = p.restHeight_m;
  cur.vel_mps.z() = 0.0;
  roll(cur);
}

}  // namespace

BallPhase phaseOf(const BallState& s, const BallModelParams& p) {
  if (s.pos_m.z() > p.restHeight_m + p.airborneHeight_m || s.vel_mps.z() > 0.1) {
    return BallPhase::Airborne;
  }
  return horizontalSpeed(s) < p.stoppedSpeed_mps ? BallPhase::Stopped : BallPhase::Rolling;
}

BallState predict(const BallState& s, double dt_s, const BallModelParams& p) {
  double left = std::max(0.0, dt_s);
  BallState out = s;
  walkSegments(
      s, p,
      [&](const BallState& start, double duration) {
        if (duration >= left) {
          out = flyFor(start, left, p);
          return true;
        }
        left -= duration;
        return false;
      },
      [&](const BallState& start) { out = rollFor(start, left, p); });
  return out;
}

std::vector<BallState> predictPath(const BallState& s, double horizon_s, double step_s,
                                   const BallModelParams& p) {
  std::vector<BallState> path;
  if (step_s <= 0.0 || horizon_s < 0.0) return path;
  const int n = static_cast<int>(std::floor(horizon_s / step_s + 1e-9));
  path.reserve(static_cast<std::size_t>(n) + 1);
  const Trajectory trajectory(s, p);
  for (int i = 0; i <= n; ++i) path.push_back(trajectory.at(i * step_s));
  return path;
}

double rollingDistance(double speed_mps, double dt_s, const BallModelParams& p) {
  const double k = p.rollingDecay_per_s;
  return speed_mps * (1.0 - std::exp(-k * dt_s)) / k;
}

double rollingStopDistance(double speed_mps, const BallModelParams& p) {
  return speed_mps / p.rollingDecay_per_s;
}

std::optional<double> rollingTimeToCover(double distance_m, double speed_mps,
                                         const BallModelParams& p) {
  if (distance_m <= 0.0) return 0.0;
  const double k = p.rollingDecay_per_s;
  if (speed_mps <= 0.0 || k * distance_m >= speed_mps) return std::nullopt;
  return -std::log(1.0 - k * distance_m / speed_mps) / k;
}

double rollingLaunchSpeed(double distance_m, double arrivalSpeed_mps, const BallModelParams& p) {
  return arrivalSpeed_mps + p.rollingDecay_per_s * std::max(0.0, distance_m);
}

std::optional<double> timeToCover(const BallState& s, double distance_m, const BallModelParams& p) {
  double remaining = distance_m;
  double elapsed = 0.0;
  std::optional<double> result;
  const double ka = p.airDecay_per_s;
  walkSegments(
      s, p,
      [&](const BallState& start, double duration) {
        const double vh = horizontalSpeed(start);
        const double covered = vh * (1.0 - std::exp(-ka * duration)) / ka;
        if (remaining <= covered) {
          result = elapsed - std::log(1.0 - ka * remaining / vh) / ka;
          return true;
        }
        remaining -= covered;
        elapsed += duration;
        return false;
      },
      [&](const BallState& start) {
        if (const auto t = rollingTimeToCover(remaining, horizontalSpeed(start), p)) {
          result = elapsed + *t;
        }
      });
  return result;
}

double timeUntilSpeedBelow(const BallState& s, double speed_mps, const BallModelParams& p) {
  if (horizontalSpeed(s) <= speed_mps) return 0.0;
  double elapsed = 0.0;
  double result = std::numeric_limits<double>::infinity();
  walkSegments(
      s, p,
      [&](const BallState& start, double duration) {
        const double vh = horizontalSpeed(start);
        if (vh <= speed_mps) {
          result = elapsed;  // the bounce that began this flight took the speed below
          return true;
        }
        const double t = std::log(vh / speed_mps) / p.airDecay_per_s;
        if (t <= duration) {
          result = elapsed + t;
          return true;
        }
        elapsed += duration;
        return false;
      },
      [&](const BallState& start) {
        const double vh = horizontalSpeed(start);
        if (speed_mps <= 0.0) return;  // exponential decay never reaches zero
        result =
            vh <= speed_mps ? elapsed : elapsed + std::log(vh / speed_mps) / p.rollingDecay_per_s;
      });
  return result;
}

Eigen::Vector2d stopPoint(const BallState& s, const BallModelParams& p) {
  Eigen::Vector2d out = s.pos_m.head<2>();
  walkSegments(
      s, p, [](const BallState&, double) { return false; },
      [&](const BallState& start) {
        out = start.pos_m.head<2>() + start.vel_mps.head<2>() / p.rollingDecay_per_s;
      });
  return out;
}

Trajectory::Trajectory(const BallState& s, const BallModelParams& p) : p_(p), next_(s) {}

Trajectory::Trajectory(const Trajectory& other)
    : p_(other.p_),
      flightCount_(other.flightCount_),
      next_(other.next_),
      rolling_(other.rolling_),
      roll_(other.roll_) {
  std::copy_n(other.flights_.begin(), flightCount_, flights_.begin());
}

Trajectory& Trajectory::operator=(const Trajectory& other) {
  if (this == &other) return *this;
  p_ = other.p_;
  flightCount_ = other.flightCount_;
  next_ = other.next_;
  rolling_ = other.rolling_;
  roll_ = other.roll_;
  std::copy_n(other.flights_.begin(), flightCount_, flights_.begin());
  return *this;
}

// One step of walkSegments: the same operations on the same states, so the stored flights and
// the rolling remainder are those the whole walk gives.
bool Trajectory::solveNext() const {
  if (rolling_) return false;
  if (flightCount_ < kMaxContacts && phaseOf(next_, p_) == BallPhase::Airborne) {
    const double ka = p_.airDecay_per_s;
    const double tc = contactTime(next_, p_);
    const double vh = horizontalSpeed(next_);
    flights_[static_cast<std::size_t>(flightCount_)] = {next_.pos_m, next_.vel_mps, tc, vh,
                                                        vh * (1.0 - std::exp(-ka * tc)) / ka};
    next_ = bounce(flyFor(next_, tc, p_), flightCount_ == 0, p_);
    ++flightCount_;
    return true;
  }
  roll_ = next_;
  roll_.pos_m.z() = p_.restHeight_m;
  roll_.vel_mps.z() = 0.0;
  rolling_ = true;
  return false;
}

// predict()'s walk over the stored segments, solving the next ones when it runs out of them.
BallState Trajectory::at(double dt_s) const {
  double left = std::max(0.0, dt_s);
  for (int i = 0; i < flightCount_ || solveNext(); ++i) {
    const Flight& f = flights_[static_cast<std::size_t>(i)];
    if (f.duration_s >= left) return flyFor(BallState{f.startPos_m, f.startVel_mps}, left, p_);
    left -= f.duration_s;
  }
  return rollFor(roll_, left, p_);
}

// timeToCover()'s walk over the stored segments, solving the next ones when it runs out.
std::optional<double> Trajectory::timeToCover(double distance_m) const {
  double remaining = distance_m;
  double elapsed = 0.0;
  const double ka = p_.airDecay_per_s;
  for (int i = 0; i < flightCount_ || solveNext(); ++i) {
    const Flight& f = flights_[static_cast<std::size_t>(i)];
    if (remaining <= f.covered_m) {
      return elapsed - std::log(1.0 - ka * remaining / f.horizontalSpeed_mps) / ka;
    }
    remaining -= f.covered_m;
    elapsed += f.duration_s;
  }
  if (const auto t = rollingTimeToCover(remaining, horizontalSpeed(roll_), p_)) return elapsed + *t;
  return std::nullopt;
}

double Trajectory::startHorizontalSpeed() const {
  if (flightCount_ > 0) return flights_[0].horizontalSpeed_mps;
  return horizontalSpeed(rolling_ ? roll_ : next_);  // the roll keeps the start's v_xy
}

// timeUntilSpeedBelow()'s walk over the stored segments, solving the next ones when it runs out.
double Trajectory::timeUntilSpeedBelow(double speed_mps) const {
  if (startHorizontalSpeed() <= speed_mps) return 0.0;
  double elapsed = 0.0;
  for (int i = 0; i < flightCount_ || solveNext(); ++i) {
    const Flight& f = flights_[static_cast<std::size_t>(i)];
    const double vh = f.horizontalSpeed_mps;
    if (vh <= speed_mps) return elapsed;  // the bounce that began this flight took it below
    const double t = std::log(vh / speed_mps) / p_.airDecay_per_s;
    if (t <= f.duration_s) return elapsed + t;
    elapsed += f.duration_s;
  }
  if (speed_mps <= 0.0) return std::numeric_limits<double>::infinity();
  const double vh = horizontalSpeed(roll_);
  return vh <= speed_mps ? elapsed : elapsed + std::log(vh / speed_mps) / p_.rollingDecay_per_s;
}

}  // namespace scorpius::ball
