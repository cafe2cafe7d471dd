// Camera presets: names, errors, and that each preset frames what it promises.

#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/overlay_tessellator.h"
#include "test_scenes.h"

namespace scorpius::render {
namespace {

TEST(Camera, ParsesEveryCommandLineName) {
  for (std::size_t i = 0; i < kCameraNames.size(); ++i) {
    auto kind = parseCameraKind(kCameraNames[i]);
    ASSERT_TRUE(kind.ok());
    EXPECT_EQ(*kind, static_cast<CameraKind>(i));
  }
}

TEST(Camera, UnknownNameListsTheValidOnes) {
  auto kind = parseCameraKind("sideline");
  ASSERT_FALSE(kind.ok());
  EXPECT_EQ(
      kind.error().message,
      "camera: unknown camera 'sideline' (valid: top, broadcast, goal-left, goal-right, ball)");
}

bool inside(const std::optional<Eigen::Vector2f>& p) {
  return p && p->x() >= 0 && p->x() < 1280 && p->y() >= 0 && p->y() < 720;
}

TEST(Camera, WholeFieldViewsShowAllFourCornersAndBothGoals) {
  const Frame frame = testing::sphereKickOff();
  const float hl = 15.0f, hw = 10.0f;  // FieldLength 30, FieldWidth 20
  for (const CameraKind kind : {CameraKind::TopDown, CameraKind::Broadcast}) {
    const CameraView camera = makeCamera(kind, frame, 1280, 720);
    for (const Eigen::Vector3f& p :
         {Eigen::Vector3f(-hl, -hw, 0), Eigen::Vector3f(hl, -hw, 0), Eigen::Vector3f(-hl, hw, 0),
          Eigen::Vector3f(hl, hw, 0), Eigen::Vector3f(-hl - 0.6f, 1.05f, 0.8f),
          Eigen::Vector3f(hl + 0.6f, -1.05f, 0.8f)}) {
      EXPECT_TRUE(inside(projectToScreen(camera, {1280, 720}, p)))
          << cameraName(kind) << " " << p.transpose();
    }
  }
}

TEST(Camera, GoalViewsShowTheirGoalBelowTheFarOne) {
  const Frame frame = testing::sphereKickOff();
  const CameraView left = makeCamera(CameraKind::BehindLeftGoal, frame, 1280, 720);
  const auto ownGoal = projectToScreen(left, {1280, 720}, {-15.0f, 0.0f, 0.4f});
  const auto farGoal = projectToScreen(left, {1280, 720}, {15.0f, 0.0f, 0.4f});
  ASSERT_TRUE(inside(ownGoal) && inside(farGoal));
  EXPECT_GT(ownGoal->y(), farGoal->y() + 200.0f);
  EXPECT_NEAR(ownGoal->x(), 640.0f, 1.0f);
}

TEST(Camera, BallFollowCentresTheBall) {
  Frame frame = testing::sphereKickOff();
  frame.ball.pos_m = Eigen::Vector3d(7.0, -4.0, 0.042);
  const CameraView camera = makeCamera(CameraKind::BallFollow, frame, 1280, 720);
  const auto ball = projectToScreen(camera, {1280, 720}, {7.0f, -4.0f, 0.0f});
  ASSERT_TRUE(ball);
  EXPECT_NEAR(ball->x(), 640.0f, 0.5f);
  EXPECT_NEAR(ball->y(), 360.0f, 0.5f);
}

}  // namespace
}  // namespace scorpius::render
