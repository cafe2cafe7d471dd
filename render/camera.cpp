#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace scorpius::render {
namespace {

constexpr float kNear_m = 0.1f;
constexpr float kFar_m = 300.0f;

float degrees(float deg) {
  return deg * std::numbers::pi_v<float> / 180.0f;
}

CameraView perspectiveView(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, float fov_deg,
                           int width, int height) {
  CameraView view;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  view.view = lookAt(eye, target, Eigen::Vector3f::UnitZ());
  view.projection = perspective(degrees(fov_deg), aspect, kNear_m, kFar_m);
  view.eye = eye;
  view.pixelsPerMetreAtUnitDistance =
      static_cast<float>(height) / (2.0f * std::tan(degrees(fov_deg) / 2.0f));
  return view;
}

// The whole field and both goals from straight above, with room for the HUD on top.
CameraView topDown(const FieldGeometry& field, int width, int height) {
  constexpr float kMargin_m = 1.0f;
  constexpr float kHudShare = 0.12f;  // fraction of the height kept free for the HUD
  float halfX = static_cast<float>(field.halfLength() + field.goalDepth_m) + kMargin_m;
  float halfY = static_cast<float>(field.halfWidth()) + kMargin_m;
  halfY /= 1.0f - kHudShare;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  if (halfX / halfY > aspect) {
    halfY = halfX / aspect;
  } else {
    halfX = halfY * aspect;
  }
  CameraView view;
  const float shiftY = halfY * kHudShare;  // moves the field down, below the HUD
  view.eye = Eigen::Vector3f(0.0f, shiftY, 60.0f);
  view.view = lookAt(view.eye, Eigen::Vector3f(0.0f, shiftY, 0.0f), Eigen::Vector3f::UnitY());
  view.projection = orthographic(halfX, halfY, 1.0f, 120.0f);
  view.orthographic = true;
  view.pixelsPerMetreAtUnitDistance = static_cast<float>(height) / (2.0f * halfY);
  return view;
}

}  // namespace

Result<CameraKind> parseCameraKind(std::string_view name) {
  for (std::size_t i = 0; i < kCameraNames.size(); ++i) {
    if (kCameraNames[i] == name) return static_cast<CameraKind>(i);
  }
  std::string valid;
  for (const auto known : kCameraNames) valid += (valid.empty() ? "" : ", ") + std::string(known);
  return Error{"camera: unknown camera '" + std::string(name) + "' (valid: " + valid + ")"};
}

CameraView makeCamera(CameraKind kind, const Frame& frame, int width, int height) {
  const auto halfL = static_cast<float>(frame.field.halfLength());
  const auto halfW = static_cast<float>(frame.field.halfWidth());
  switch (kind) {
    case CameraKind::TopDown:
      return topDown(frame.field, width, height);
    case CameraKind::Broadcast: {  // behind the near (y < 0) touchline, high, like TV
      // Placed for 30 x 20 m so that all four corners fit a 16:9 frame; scaled for other sizes.
      const float s = std::max(halfL / 15.0f, halfW / 10.0f);
      return perspectiveView({0.0f, -26.0f * s, 17.0f * s}, {0.0f, 0.5f * s, 0.0f}, 42.0f, width,
                             height);
    }
    case CameraKind::BehindLeftGoal:
      return perspectiveView({-halfL - 6.0f, 0.0f, 4.5f}, {-halfL + 9.0f, 0.0f, 0.0f}, 55.0f, width,
                             height);
    case CameraKind::BehindRightGoal:
      return perspectiveView({halfL + 6.0f, 0.0f, 4.5f}, {halfL - 9.0f, 0.0f, 0.0f}, 55.0f, width,
                             height);
    case CameraKind::BallFollow: {
      const Eigen::Vector3f ball = frame.ball.pos_m.cast<float>();
      const Eigen::Vector3f target(ball.x(), ball.y(), 0.0f);
      return perspectiveView(target + Eigen::Vector3f(0.0f, -7.0f, 4.5f), target, 45.0f, width,
                             height);
    }
  }
  return topDown(frame.field, width, height);
}

Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float verticalFov_rad, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(verticalFov_rad / 2.0f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2.0f * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1.0f;
  return m;
}

Eigen::Matrix4f orthographic(float halfWidth, float halfHeight, float near_m, float far_m) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 1.0f / halfWidth;
  m(1, 1) = 1.0f / halfHeight;
  m(2, 2) = -2.0f / (far_m - near_m);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

}  // namespace scorpius::render
