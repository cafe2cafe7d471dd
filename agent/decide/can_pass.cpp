#include "agent/decide/can_pass.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "agent/decide/can_shoot_to_position.h"
#include "agent/decide/time_models.h"
#include "soccer/ball_model.h"
#include "soccer/ball_trajectory.h"

namespace scorpius::agent {
namespace {

constexpr double kNever_s = std::numeric_limits<double>::infinity();
constexpr double kMinConfidence = 0.2;  // receivers we barely know are not candidates

struct PathPoint {
  Eigen::Vector2d p;
  double along_m;
  double ballTime_s;  // t1 + ball time + E2
  bool overhead;      // too high to intercept
};

// `ball`: the trajectory of `launch`.
std::vector<PathPoint> pathPoints(const BallState& launch, const ball::Trajectory& ball,
                                  const Eigen::Vector2d& target, double t1,
                                  const PassTypeParams& type, const AgentParams& p) {
  std::vector<PathPoint> out;
  const Eigen::Vector2d from = launch.pos_m.head<2>();
  const double len = (target - from).norm();
  const Eigen::Vector2d u =
      len > 1e-9 ? Eigen::Vector2d((target - from) / len) : Eigen::Vector2d::UnitX();
  const int n = std::max(1, static_cast<int>(std::ceil(len / p.pass.pathStep_m)));
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 1; i <= n; ++i) {
    const double s = len * i / n;
    const auto t = ball.timeToCover(s);
    if (!t) break;
    const double z = ball.at(*t).pos_m.z();
    out.push_back({from + s * u, s, t1 + p.body.kickDelay_s + *t + type.E2_s,
                   z > p.players.maxInterceptHeight_m});
  }
  return out;
}

// Opponent i against the path: the point with the least margin t(i) - t1(i).
PassOpponentTrace checkOpponent(const PlayerBelief& o, const std::vector<PathPoint>& path,
                                const PassTypeParams& type, double maxError, const AgentParams& p,
                                BoundScratch& scratch) {
  PassOpponentTrace out;
  out.opponent = o.id;
  // playerTimeLowerBound <= playerTimeTo, so a point whose bound cannot beat the least margin
  // so far cannot with its exact time either (an exact prune, it changes no result); a run of
  // points is bounded at once by the nearest point of its segment, its widest reach and its
  // latest ball.
  const double widen = std::tan(maxError);
  const auto reachAt = [&](const PathPoint& pt) {
    return p.players.opponentReach_m + type.E1_m + pt.along_m * widen;
  };
  const auto blockBound = [&](int first, int last) {
    const PathPoint& a = path[static_cast<std::size_t>(first)];
    const PathPoint& b = path[static_cast<std::size_t>(last)];
    double latest = a.ballTime_s;
    for (int k = first + 1; k <= last; ++k) {
      latest = std::max(latest, path[static_cast<std::size_t>(k)].ballTime_s);
    }
    return p.players.reaction_s +
           playerTimeLowerBoundToSegment(o.pos_m, o.vel_mps, a.p, b.p,
                                         std::max(reachAt(a), reachAt(b)), p.body) -
           latest;
  };
  const auto pointBound = [&](int k) -> std::optional<double> {
    const PathPoint& pt = path[static_cast<std::size_t>(k)];
    if (pt.overhead) return std::nullopt;
    return p.players.reaction_s +
           playerTimeLowerBound(o.pos_m, o.vel_mps, pt.p, reachAt(pt), p.body) - pt.ballTime_s;
  };
  LeastMargin least{kNever_s};
  const auto visit = [&](int k) {
    const PathPoint& pt = path[static_cast<std::size_t>(k)];
    const double t =
        p.players.reaction_s + playerTimeTo(o.pos_m, o.vel_mps, pt.p, reachAt(pt), p.body);
    if (!least.improves(t - pt.ballTime_s, k)) return;
    least = {t - pt.ballTime_s, k};
    out.p_m = pt.p;
    out.t_s = t;
    out.t1_s = pt.ballTime_s;
  };
  visitBlocksByBound(
      static_cast<int>(path.size()), least, blockBound, [](int, int) {}, pointBound, visit,
      scratch.blocks, scratch.points);
  out.intercepts = least.value <= 0.0;
  return out;
}

// The least time of any opponent to come within its reach (+ extraReach) of `at`. An opponent
// whose lower bound is not below the least so far cannot lower it (an exact prune: the least
// of a set is the same whatever is skipped above it).
double nearestOpponentTime(const WorldModel& wm, const Eigen::Vector2d& at, double extraReach,
                           const AgentParams& p) {
  const double reach = p.players.opponentReach_m + extraReach;
  double best = kNever_s;
  for (const auto& o : wm.opponents) {
    if (playerTimeLowerBound(o.pos_m, o.vel_mps, at, reach, p.body) >= best) continue;
    best = std::min(best, playerTimeTo(o.pos_m, o.vel_mps, at, reach, p.body));
  }
  return best;
}

// canPass with the cycle's shared work passed in: t2 (the nearest opponent's time to the
// ball, the same for every candidate) and the scratch space of the opponents' checks.
PassCandidateTrace passTo(const WorldModel& wm, const PlayerBelief& receiver,
                          const PassRequest& request, double t2, BoundScratch& scratch,
                          const AgentParams& p) {
  const PassTypeParams& type = p.pass.of(request.type);
  PassCandidateTrace out;
  out.receiver = receiver.id;
  out.type = request.type;
  out.target_m = receiver.pos_m;
  out.maxPassError_rad = request.maxPassError_rad;
  out.secureTime_s = type.secureTime_s;
  std::optional<ball::Trajectory> flight;
  out.shot = canShootToPosition(wm, {receiver.pos_m, type.arrivalSpeed_mps, false}, p, flight);
  if (!out.shot.ok) {
    out.refusal = out.shot.refusal;
    out.risk = 1.0;
    return out;
  }
  const Eigen::Vector2d d = receiver.pos_m - wm.ballPos();
  const double dir = std::atan2(d.y(), d.x());
  out.t1_s = timeBehindBall(wm, dir, p) + type.behindError_m / p.body.maxSpeed_mps;
  out.t2_s = t2;
  const BallState launch =
      launchedBall(wm.ballPos(), dir, out.shot.elevation_rad, out.shot.power, p);
  // The shot's own trajectory is this kick's (the same direction, elevation and power).
  if (!flight) flight.emplace(launch, p.ballModel);
  const auto path = pathPoints(launch, *flight, receiver.pos_m, out.t1_s, type, p);
  out.ballTime_s = path.empty() ? kNever_s : path.back().ballTime_s - out.t1_s;
  double minMargin = out.t2_s - out.t1_s;
  out.opponents.reserve(wm.opponents.size());
  for (const auto& o : wm.opponents) {
    out.opponents.push_back(checkOpponent(o, path, type, request.maxPassError_rad, p, scratch));
    minMargin = std::min(minMargin, out.opponents.back().t_s - out.opponents.back().t1_s);
  }
  out.receiverMargin_s = nearestOpponentTime(wm, receiver.pos_m, type.E1_m, p) +
                         p.players.reaction_s - (out.t1_s + out.ballTime_s);
  // 0 with a full Secure-pass margin to spare, 0.5 at a dead heat, 1 a Secure Time too late.
  out.risk = std::clamp(0.5 - minMargin / (2.0 * p.pass.secure.secureTime_s), 0.0, 1.0);
  const bool intercepted = std::any_of(out.opponents.begin(), out.opponents.end(),
                                       [](const PassOpponentTrace& o) { return o.intercepts; });
  out.refusal = out.t1_s >= out.t2_s                       ? Refusal::OpponentFirstToBall
                : intercepted                              ? Refusal::Intercepted
                : out.receiverMargin_s < type.secureTime_s ? Refusal::ReceiverPressed
                                                           : Refusal::Accepted;
  out.ok = out.refusal == Refusal::Accepted;
  return out;
}

}  // namespace

PassCandidateTrace canPass(const WorldModel& wm, const PlayerBelief& receiver,
                           const PassRequest& request, const AgentParams& p) {
  BoundScratch scratch;
  return passTo(wm, receiver, request, nearestOpponentTime(wm, wm.ballPos(), 0.0, p), scratch, p);
}

PassTrace evaluatePasses(const WorldModel& wm, const PassChooser& choose, const AgentParams& p) {
  PassTrace out;
  out.evaluated = true;
  std::optional<double> t2;  // asked once, when there is a candidate
  BoundScratch scratch;
  for (const auto& mate : wm.teammates) {
    if (mate.confidence < kMinConfidence) continue;
    if ((mate.pos_m - wm.ballPos()).norm() > p.pass.maxPassDistance_m) continue;
    if (!t2) t2 = nearestOpponentTime(wm, wm.ballPos(), 0.0, p);
    out.candidates.push_back(passTo(wm, mate, choose(mate), *t2, scratch, p));
  }
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    const auto& c = out.candidates[i];
    if (!c.ok) continue;
    if (out.chosen < 0) {
      out.chosen = static_cast<int>(i);
      continue;
    }
    const auto& b = out.candidates[static_cast<std::size_t>(out.chosen)];
    if (c.risk < b.risk - 1e-9 ||
        (std::abs(c.risk - b.risk) <= 1e-9 && c.target_m.x() > b.target_m.x())) {
      out.chosen = static_cast<int>(i);
    }
  }
  return out;
}

}  // namespace scorpius::agent
