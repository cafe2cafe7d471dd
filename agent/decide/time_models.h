#pragma once
// Time models behind the phase-1 decision makers: how long a player needs to reach a point
// (the drive's first-order response, simspark-protocols.md §5.5.4), what ball a kick launches
// (§5.5.3 scaled by the server profile), and our time to get behind the ball (the paper's Tr).

#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "soccer/frame.h"

namespace scorpius::agent {

// Time to cover distance_m from speed v0 along the way: s(t) = vT t - (vT - v0) tau (1 - e^-t/tau).
[[nodiscard]] double travelTime(double distance_m, const BodyParams& body, double v0_mps = 0.0);

// A lower bound of travelTime, in closed form, for the makers' exact prunes: with
// 1 - e^-x >= x / (1 + x), s(t) <= vT t - (vT - v0) tau t / (tau + t), whose root is a quadratic's.
// Equal to d / vT for v0 = vT, and within about tau / 3 of the time for a player at rest.
[[nodiscard]] double travelTimeLowerBound(double distance_m, const BodyParams& body,
                                          double v0_mps = 0.0);

// Distance covered in t seconds from rest at full drive.
[[nodiscard]] double travelDistance(double t_s, const BodyParams& body);

// A player's time to come within reach_m of a point, its velocity towards the point counted.
[[nodiscard]] double playerTimeTo(const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                                  const Eigen::Vector2d& to, double reach_m,
                                  const BodyParams& body);

// A lower bound of playerTimeTo (travelTimeLowerBound on the same distance and speed).
[[nodiscard]] double playerTimeLowerBound(const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                                          const Eigen::Vector2d& to, double reach_m,
                                          const BodyParams& body);

// A lower bound of playerTimeLowerBound (so of playerTimeTo) to every point within about 1e-9 m
// of the segment [a, b], reach_m at most: the nearest point of the segment and the player's
// whole speed counted towards it (the bound grows with the distance and falls with the speed).
[[nodiscard]] double playerTimeLowerBoundToSegment(const Eigen::Vector2d& from,
                                                   const Eigen::Vector2d& vel,
                                                   const Eigen::Vector2d& a,
                                                   const Eigen::Vector2d& b, double reach_m,
                                                   const BodyParams& body);

// The ball right after a kick from `ball` towards direction_rad (own frame).
[[nodiscard]] BallState launchedBall(const Eigen::Vector2d& ball, double direction_rad,
                                     double elevation_rad, double power, const AgentParams& p);

// Kick power that launches a ball at speed_mps (ground or airborne scale).
[[nodiscard]] double powerForSpeed(double speed_mps, bool airborne, const BodyParams& body);

// The point behind the ball from which a kick goes in direction_rad.
[[nodiscard]] Eigen::Vector2d behindBallPoint(const Eigen::Vector2d& ball, double direction_rad,
                                              double distance_m);

// The paper's Tr: our time to get behind the ball for a kick in direction_rad, walking around
// the ball when we stand on the wrong side, plus the kick's own delay.
[[nodiscard]] double timeBehindBall(const WorldModel& wm, double direction_rad,
                                    const AgentParams& p);

// The least margin over a path's points, the points visited in any order: ties go to the
// lowest index, so the result is the one a forward scan keeping strict improvements finds.
// With a lower bound per point, a point whose bound cannot improve is skipped unevaluated; the
// makers visit the point with the least bound first so that the rest mostly are.
struct LeastMargin {
  double value;    // the margin to beat (a forward scan's starting value)
  int index = -1;  // the point holding it; -1 for the starting value

  [[nodiscard]] bool improves(double margin, int i) const {
    return margin < value || (margin == value && index >= 0 && i < index);
  }
  [[nodiscard]] bool pruned(double lowerBound, int i) const {
    return lowerBound > value || (lowerBound == value && !(index >= 0 && i < index));
  }
};

// A candidate point of a path with a lower bound of its margin.
struct BoundedPoint {
  double bound;
  int index;
  bool operator<(const BoundedPoint& o) const {
    return bound < o.bound || (bound == o.bound && index < o.index);
  }
};

// Visits the points in ascending order of their bounds, skipping those whose bound cannot
// improve `least` (which `visit(index)` updates): the first visits find the least margin, the
// rest then fall to the prune, and once one bound is above the least margin all later are.
template <typename Visit>
void visitByBound(std::vector<BoundedPoint>& points, const LeastMargin& least, Visit&& visit) {
  std::sort(points.begin(), points.end());
  for (const BoundedPoint& b : points) {
    if (b.bound > least.value) break;
    if (!least.pruned(b.bound, b.index)) visit(b.index);
  }
}

// Scratch space of visitBlocksByBound, kept by a maker across its paths.
struct BoundScratch {
  std::vector<BoundedPoint> blocks;
  std::vector<BoundedPoint> points;
};

// Consecutive path points bounded together by visitBlocksByBound.
inline constexpr int kBoundBlock = 16;

// visitByBound over points 0..n-1 in blocks of kBoundBlock: `blockBound(first, last)` is a lower
// bound of every margin in [first, last], `pointBound(i)` of point i's (nullopt: no margin, the
// point is skipped). Blocks go in ascending bound order and fall to the prune as a whole (by
// their lowest index, which is LeastMargin's tie rule), so most points of a long path never get
// a bound of their own. The least margin and its point do not depend on the order (LeastMargin),
// so the result is the one a forward scan over every point finds. `blocks` and `points` are
// scratch space, passed in so that the hot loops do not allocate.
// `enterBlock(first, last)` runs before the points of a block get their bounds.
template <typename BlockBound, typename EnterBlock, typename PointBound, typename Visit>
void visitBlocksByBound(int n, const LeastMargin& least, BlockBound&& blockBound,
                        EnterBlock&& enterBlock, PointBound&& pointBound, Visit&& visit,
                        std::vector<BoundedPoint>& blocks, std::vector<BoundedPoint>& points) {
  blocks.clear();
  for (int first = 0; first < n; first += kBoundBlock) {
    blocks.push_back({blockBound(first, std::min(n, first + kBoundBlock) - 1), first});
  }
  std::sort(blocks.begin(), blocks.end());
  for (const BoundedPoint& b : blocks) {
    if (b.bound > least.value) break;
    if (least.pruned(b.bound, b.index)) continue;
    points.clear();
    const int last = std::min(n, b.index + kBoundBlock);
    enterBlock(b.index, last - 1);
    for (int i = b.index; i < last; ++i) {
      if (const auto bound = pointBound(i)) points.push_back({*bound, i});
    }
    visitByBound(points, least, visit);
  }
}

}  // namespace scorpius::agent
