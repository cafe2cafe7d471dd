#pragma once
// Camera presets: where the renderer looks from, as view and projection matrices built from a
// Frame (field size for the fixed views, the ball for ball-follow).

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "soccer/frame.h"
#include "soccer/result.h"

namespace scorpius::render {

enum class CameraKind { TopDown, Broadcast, BehindLeftGoal, BehindRightGoal, BallFollow };

// The command-line names, in CameraKind order.
inline constexpr std::array<std::string_view, 5> kCameraNames = {"top", "broadcast", "goal-left",
                                                                 "goal-right", "ball"};

constexpr std::string_view cameraName(CameraKind kind) {
  return kCameraNames[static_cast<std::size_t>(kind)];
}

// "top" -> TopDown, ...; an unknown name gives an error listing the valid ones.
Result<CameraKind> parseCameraKind(std::string_view name);

struct CameraView {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  bool orthographic = false;
  float pixelsPerMetreAtUnitDistance = 1.0f;  // perspective: px per metre at 1 m; ortho: px/m

  [[nodiscard]] Eigen::Matrix4f viewProjection() const { return projection * view; }
};

// The view of `frame` from `kind` for an image of width x height pixels.
CameraView makeCamera(CameraKind kind, const Frame& frame, int width, int height);

// Standard GL matrices (right-handed, camera looking down its -z).
Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up);
Eigen::Matrix4f perspective(float verticalFov_rad, float aspect, float near_m, float far_m);
Eigen::Matrix4f orthographic(float halfWidth, float halfHeight, float near_m, float far_m);

}  // namespace scorpius::render
