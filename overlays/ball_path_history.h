#pragma once
// BallPathHistory: where the ball actually went, kept by the caller from the frames it has,
// so the ball-path layer can draw the actual path beside the predicted one (paper Fig. 1).
// buildOverlays stays a pure function: the caller passes `pathAfter(...)` in OverlayOptions.

#include <cstddef>
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "soccer/frame.h"

namespace scorpius::overlays {

struct TimedBallPoint {
  double time_s = 0.0;
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();
};

class BallPathHistory {
 public:
  explicit BallPathHistory(double keep_s = 30.0) : keep_s_(keep_s) {}

  // Frames in time order; a frame at an earlier time (a replay jumping back) starts afresh,
  // and one at the same time replaces the last point.
  void add(const Frame& frame);
  // The ball from time_s (interpolated) for duration_s, at every recorded frame.
  [[nodiscard]] std::vector<Eigen::Vector3d> pathAfter(double time_s, double duration_s) const;
  [[nodiscard]] std::size_t size() const { return points_.size(); }

 private:
  double keep_s_;
  std::deque<TimedBallPoint> points_;
};

}  // namespace scorpius::overlays
