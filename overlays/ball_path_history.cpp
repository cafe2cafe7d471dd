#include "overlays/ball_path_history.h"

#include <algorithm>

namespace scorpius::overlays {

void BallPathHistory::add(const Frame& frame) {
  const double t = frame.game.time_s;
  if (!points_.empty() && t < points_.back().time_s) points_.clear();
  if (!points_.empty() && t == points_.back().time_s) points_.pop_back();
  points_.push_back({t, frame.ball.pos_m});
  while (points_.front().time_s < t - keep_s_) points_.pop_front();
}

std::vector<Eigen::Vector3d> BallPathHistory::pathAfter(double time_s, double duration_s) const {
  std::vector<Eigen::Vector3d> out;
  const auto first =
      std::lower_bound(points_.begin(), points_.end(), time_s,
                       [](const TimedBallPoint& p, double t) { return p.time_s < t; });
  if (first == points_.end()) return out;
  if (first != points_.begin() && first->time_s > time_s) {
    const auto& a = *(first - 1);
    const auto& b = *first;
    const double f = (time_s - a.time_s) / (b.time_s - a.time_s);
    out.push_back(a.pos_m + f * (b.pos_m - a.pos_m));
  }
  for (auto it = first; it != points_.end() && it->time_s <= time_s + duration_s; ++it) {
    out.push_back(it->pos_m);
  }
  return out;
}

}  // namespace scorpius::overlays
