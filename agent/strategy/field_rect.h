#pragma once
// FieldRect: an axis-aligned rectangle on the field (a strategic area), metres.

#include <algorithm>

#include <Eigen/Core>

namespace scorpius::agent {

struct FieldRect {
  Eigen::Vector2d min_m = Eigen::Vector2d::Zero();  // lower-left corner (smallest x, y)
  Eigen::Vector2d max_m = Eigen::Vector2d::Zero();  // upper-right corner

  [[nodiscard]] Eigen::Vector2d centre() const { return 0.5 * (min_m + max_m); }
  [[nodiscard]] Eigen::Vector2d size() const { return max_m - min_m; }
  [[nodiscard]] bool contains(const Eigen::Vector2d& p, double tolerance_m = 1e-9) const {
    return p.x() >= min_m.x() - tolerance_m && p.x() <= max_m.x() + tolerance_m &&
           p.y() >= min_m.y() - tolerance_m && p.y() <= max_m.y() + tolerance_m;
  }
  [[nodiscard]] Eigen::Vector2d clamp(const Eigen::Vector2d& p) const {
    return {std::clamp(p.x(), min_m.x(), max_m.x()), std::clamp(p.y(), min_m.y(), max_m.y())};
  }
  [[nodiscard]] FieldRect translated(const Eigen::Vector2d& d_m) const {
    return {min_m + d_m, max_m + d_m};
  }
};

}  // namespace scorpius::agent
