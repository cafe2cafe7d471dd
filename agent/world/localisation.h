#pragma once
// Self-localisation from the flags and goal posts seen in polar coordinates
// (simspark-protocols.md §4.4 and §5.5.7). Works in WORLD (field) axes, because landmark names
// and vision angles are not mirrored for the right team; the estimator turns the result into
// the own-side frame.

#include <optional>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "protocol/agent_perceptors.h"
#include "soccer/field_geometry.h"

namespace scorpius::agent {

// World position of a landmark by its wire name (F1L ... G2R); nullopt for other names.
[[nodiscard]] std::optional<Eigen::Vector3d> landmarkPosition(std::string_view name,
                                                              const FieldGeometry& field);

// The camera-relative vector of a polar observation, turned by the camera's yaw and tilt into
// world axes: d (cos(v+tilt) cos(h+yaw), cos(v+tilt) sin(h+yaw), sin(v+tilt)).
[[nodiscard]] Eigen::Vector3d polarToWorld(const protocol::Polar& pol, double yaw_rad,
                                           double tilt_rad);

struct LandmarkFix {
  Eigen::Vector3d camera_m = Eigen::Vector3d::Zero();  // world position of the camera
  double yaw_rad = 0.0;       // world yaw of the camera frame (the pan for a static camera)
  bool yawEstimated = false;  // false: the given yaw was used
  int used = 0;               // landmarks used
  double rms_m = 0.0;         // residual of the fit
};

// Fits the camera pose to the landmarks seen. The yaw is estimated (2-D Procrustes) when at
// least two landmarks are seen far enough apart in bearing; otherwise `knownYaw_rad` is used.
// nullopt when no landmark is seen.
[[nodiscard]] std::optional<LandmarkFix> fixFromLandmarks(
    std::span<const protocol::SeenLandmark> seen, double knownYaw_rad, double tilt_rad,
    const FieldGeometry& field);

}  // namespace scorpius::agent
