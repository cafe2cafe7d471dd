#include "agent/decide/find_opponent_to_mark.h"

#include "agent/decide/time_models.h"

namespace scorpius::agent {
namespace {

constexpr double kMinConfidence = 0.1;
constexpr double kReachWeight_per_s = 0.05;  // threat points one second of running is worth

bool isMarked(const WorldModel& wm, const PlayerBelief& o, const AgentParams& p) {
  for (const auto& mate : wm.teammates) {
    if ((mate.pos_m - o.pos_m).norm() <= p.mark.markedRadius_m) return true;
    if (mate.id.unum < wm.markedBy.size() && wm.markedBy[mate.id.unum] == o.id.unum) return true;
  }
  return false;
}

// Near our goal and near the ball is dangerous: both terms fall from 1 with distance.
double threatOf(const WorldModel& wm, const Eigen::Vector2d& pos) {
  const double toGoal = (pos - wm.ownGoal()).norm();
  const double toBall = wm.ball.known() ? (pos - wm.ballPos()).norm() : 30.0;
  return 1.0 / (1.0 + toGoal / 10.0) + 0.5 / (1.0 + toBall / 5.0);
}

}  // namespace

Eigen::Vector2d markPoint(const WorldModel& wm, const Eigen::Vector2d& opponent, MarkMode mode,
                          double distance_m) {
  const Eigen::Vector2d towards =
      mode == MarkMode::Player && wm.ball.known() ? wm.ballPos() : wm.ownGoal();
  const Eigen::Vector2d d = towards - opponent;
  const double n = d.norm();
  if (n < 1e-9) return opponent;
  return opponent + d * (std::min(distance_m, n) / n);
}

MarkTrace findOpponentToMark(const WorldModel& wm, const FieldRect& area, MarkMode mode,
                             const AgentParams& p) {
  MarkTrace out;
  out.evaluated = true;
  out.areaMin_m = area.min_m;
  out.areaMax_m = area.max_m;
  out.mode = mode;
  double best = -1e9;
  for (const auto& o : wm.opponents) {
    if (o.confidence < kMinConfidence || !area.contains(o.pos_m)) continue;
    MarkCandidateTrace c;
    c.opponent = o.id;
    c.pos_m = o.pos_m;
    c.alreadyMarked = isMarked(wm, o, p);
    const Eigen::Vector2d point = markPoint(wm, o.pos_m, mode, p.mark.markSecureDistance_m);
    c.reachTime_s = travelTime((point - wm.me.pos_m).norm(), p.body);
    c.threat = threatOf(wm, o.pos_m);
    const double score = c.threat - kReachWeight_per_s * c.reachTime_s;
    if (!c.alreadyMarked && score > best) {
      best = score;
      out.opponent = o.id;
      out.markPoint_m = point;
      out.ok = true;
    }
    out.candidates.push_back(c);
  }
  out.refusal = out.ok ? Refusal::Accepted : Refusal::NoCandidate;
  return out;
}

}  // namespace scorpius::agent
