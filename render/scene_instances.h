#pragma once
// The lit part of the scene as mesh instances: goal frames, the ball, sphere agents and Nao
// robots (one instance per body part, posed by the part's world transform and sSc scale).

#include <vector>

#include <Eigen/Core>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/mesh_library.h"
#include "soccer/frame.h"

namespace scorpius::render {

struct MeshInstance {
  Model model = Model::UnitBox;
  Eigen::Matrix4f world = Eigen::Matrix4f::Identity();
  Rgba colour;
};

// The ball is never drawn smaller than this radius on screen: at its true 0.042 m it would be
// under 2 px in the top-down 720p view and vanish between pixels (docs/rendering.md).
inline constexpr float kMinBallRadius_px = 3.5f;

void appendGoalFrames(const FieldGeometry& field, std::vector<MeshInstance>& out);
void appendBall(const Frame& frame, const CameraView& camera, std::vector<MeshInstance>& out);
void appendPlayers(const Frame& frame, std::vector<MeshInstance>& out);

}  // namespace scorpius::render
