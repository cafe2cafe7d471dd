#include "agent/world/localisation.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace scorpius::agent {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Below this spread of bearings, the yaw of a fit is worse than the tracked pan: 0.15 deg of
// angle noise over a small baseline turns into degrees of yaw.
constexpr double kMinBearingSpread_rad = 20.0 * kDeg;

struct Pair {
  Eigen::Vector3d world;  // landmark
  Eigen::Vector3d rel;    // observed, camera yaw 0
  double bearing_rad;
};

// Whether some two bearings are at least min_rad apart on the circle.
bool bearingsSpreadAtLeast(const std::vector<Pair>& pairs, double min_rad) {
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    for (std::size_t j = i + 1; j < pairs.size(); ++j) {
      const double d =
          std::remainder(pairs[i].bearing_rad - pairs[j].bearing_rad, 2.0 * std::numbers::pi);
      if (std::abs(d) >= min_rad) return true;  // the widest pair can only be wider
    }
  }
  return false;
}

// Least-squares yaw of world = p + R(yaw) rel over the horizontal components.
double procrustesYaw(const std::vector<Pair>& pairs) {
  Eigen::Vector2d cw = Eigen::Vector2d::Zero(), cr = Eigen::Vector2d::Zero();
  for (const auto& p : pairs) {
    cw += p.world.head<2>();
    cr += p.rel.head<2>();
  }
  cw /= static_cast<double>(pairs.size());
  cr /= static_cast<double>(pairs.size());
  double sc = 0.0, ss = 0.0;
  for (const auto& p : pairs) {
    const Eigen::Vector2d w = p.world.head<2>() - cw;
    const Eigen::Vector2d r = p.rel.head<2>() - cr;
    sc += r.dot(w);
    ss += r.x() * w.y() - r.y() * w.x();
  }
  return std::atan2(ss, sc);
}

}  // namespace

std::optional<Eigen::Vector3d> landmarkPosition(std::string_view name, const FieldGeometry& field) {
  if (name.size() != 3) return std::nullopt;
  const double x = name[2] == 'L' ? -field.halfLength() : (name[2] == 'R' ? field.halfLength() : 0);
  if (x == 0.0) return std::nullopt;
  const double sign = name[1] == '1' ? 1.0 : (name[1] == '2' ? -1.0 : 0.0);
  if (sign == 0.0) return std::nullopt;
  if (name[0] == 'F') return Eigen::Vector3d(x, sign * field.halfWidth(), 0.0);
  if (name[0] == 'G') return Eigen::Vector3d(x, sign * field.goalWidth_m / 2, field.goalHeight_m);
  return std::nullopt;
}

Eigen::Vector3d polarToWorld(const protocol::Polar& pol, double yaw_rad, double tilt_rad) {
  const double h = pol.horizontal_deg * kDeg + yaw_rad;
  const double v = pol.vertical_deg * kDeg + tilt_rad;
  return pol.dist_m *
         Eigen::Vector3d(std::cos(v) * std::cos(h), std::cos(v) * std::sin(h), std::sin(v));
}

std::optional<LandmarkFix> fixFromLandmarks(std::span<const protocol::SeenLandmark> seen,
                                            double knownYaw_rad, double tilt_rad,
                                            const FieldGeometry& field) {
  std::vector<Pair> pairs;
  pairs.reserve(seen.size());
  for (const auto& s : seen) {
    const auto world = landmarkPosition(s.name, field);
    if (!world) continue;
    pairs.push_back({*world, polarToWorld(s.pol, 0.0, tilt_rad), s.pol.horizontal_deg * kDeg});
  }
  if (pairs.empty()) return std::nullopt;
  LandmarkFix fix;
  fix.used = static_cast<int>(pairs.size());
  fix.yawEstimated = pairs.size() >= 2 && bearingsSpreadAtLeast(pairs, kMinBearingSpread_rad);
  fix.yaw_rad = fix.yawEstimated ? procrustesYaw(pairs) : knownYaw_rad;
  const double c = std::cos(fix.yaw_rad), s = std::sin(fix.yaw_rad);
  std::vector<Eigen::Vector3d> rotated;
  rotated.reserve(pairs.size());
  for (const auto& p : pairs) {
    rotated.emplace_back(c * p.rel.x() - s * p.rel.y(), s * p.rel.x() + c * p.rel.y(), p.rel.z());
    fix.camera_m += p.world - rotated.back();
  }
  fix.camera_m /= static_cast<double>(pairs.size());
  double sq = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    sq += (pairs[i].world - rotated[i] - fix.camera_m).squaredNorm();
  }
  fix.rms_m = std::sqrt(sq / static_cast<double>(pairs.size()));
  return fix;
}

}  // namespace scorpius::agent
