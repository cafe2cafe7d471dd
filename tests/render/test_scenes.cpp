#include "test_scenes.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace scorpius::render::testing {
namespace {

using V = Eigen::Vector3d;

// Left-team 4-4-2 at its own kick-off, x < 0 (the attacking direction is +x); the right team
// mirrors it, with its forwards outside the centre circle (r = 2 m) as the rules demand.
constexpr std::array<std::array<double, 2>, 11> kLeftKickOff = {{
    {-14.0, 0.0},  // 1 goalkeeper
    {-10.0, -6.0},
    {-10.5, -2.0},
    {-10.5, 2.0},
    {-10.0, 6.0},  // 2-5 defenders
    {-5.5, -6.5},
    {-6.0, -2.2},
    {-6.0, 2.2},
    {-5.5, 6.5},  // 6-9 midfielders
    {-0.35, 0.0},
    {-2.5, -3.0},  // 10 kicker, 11 forward
}};

Player sphere(Side side, int unum, double x, double y, double heading) {
  Player p;
  p.id = PlayerId{side, static_cast<std::uint8_t>(unum)};
  p.kind = BodyKind::Sphere;
  p.radius_m = 0.22;
  p.pos_m = Eigen::Vector3d(x, y, p.radius_m);
  p.heading_rad = heading;
  return p;
}

}  // namespace

Frame sphereKickOff() {
  Frame frame;
  frame.index = 15620;
  frame.game.time_s = 312.46;
  frame.game.half = 1;
  frame.game.scoreLeft = 2;
  frame.game.scoreRight = 1;
  frame.game.playMode = PlayMode::KickOffLeft;
  frame.game.teamLeft = "Scorpius";
  frame.game.teamRight = "Baseline";
  frame.ball.pos_m = Eigen::Vector3d(0.0, 0.0, frame.field.ballRadius_m);
  for (int i = 0; i < 11; ++i) {
    const auto& [x, y] = kLeftKickOff[static_cast<std::size_t>(i)];
    frame.players.push_back(sphere(Side::Left, i + 1, x, y, 0.0));
  }
  for (int i = 0; i < 11; ++i) {
    auto [x, y] = kLeftKickOff[static_cast<std::size_t>(i)];
    if (i == 9) x = -2.6, y = 1.2;  // the right team's forwards wait outside the circle
    if (i == 10) x = -2.5, y = -1.6;
    frame.players.push_back(sphere(Side::Right, i + 1, -x, -y, std::numbers::pi));
  }
  return frame;
}

DrawList overlaySampler() {
  DrawList list;
  list.setLayer(1);
  list.setSpace(Space::World);
  list.setSource(Source{10, 1, "pass"});
  list.addCone(V(-0.35, 0, 0), 0.6, 0.25, 6.0, {1.0f, 0.85f, 0.1f, 0.35f});
  list.addLine(V(-0.35, 0, 0), V(-6.0, 2.2, 0), {0.1f, 1.0f, 0.2f, 0.9f}, 3.0f);
  list.addLine(V(-0.35, 0, 0), V(-5.5, -6.5, 0), {1.0f, 0.3f, 0.1f, 0.9f}, 1.0f);
  list.setLayer(2);
  list.setSource(Source{0, 0, "areas"});
  list.addConvexPolyFilled({V(-12, -8, 0), V(-4, -8, 0), V(-4, -3, 0), V(-12, -3, 0)},
                           {0.3f, 0.3f, 1.0f, 0.25f});
  list.addDisc(V(-6.0, 2.2, 0), 1.5, {1.0f, 1.0f, 1.0f, 0.2f});
  list.addDisc(V(-10.5, 2.0, 0), 1.0, {1.0f, 0.2f, 0.2f, 1.0f}, false, 2.0f);
  list.addPolyline({V(0, 0, 0), V(2, 1.5, 0), V(4, 2.2, 0), V(6, 2.4, 0), V(8, 2.1, 0)},
                   {1.0f, 1.0f, 0.0f, 1.0f}, 2.0f);
  list.addPolyline({V(8, -6, 0), V(12, -6, 0), V(12, -2, 0)}, {0.0f, 1.0f, 1.0f, 1.0f}, 1.5f, true);
  list.addText(V(8, 2.1, 0.3), "t=1.2s", {1.0f, 1.0f, 0.0f, 1.0f}, 14.0f, TextAnchor::Bottom);
  list.setLayer(5);
  list.setSpace(Space::Screen);
  list.setSource(Source{0, 0, "legend"});
  list.addConvexPolyFilled({V(16, 560, 0), V(236, 560, 0), V(236, 704, 0), V(16, 704, 0)},
                           {0.0f, 0.0f, 0.0f, 0.6f});
  const std::array<std::pair<const char*, Rgba>, 3> legend = {{
      {"secure pass", {0.1f, 1.0f, 0.2f, 1.0f}},
      {"risky pass", {1.0f, 0.3f, 0.1f, 1.0f}},
      {"ball path", {1.0f, 1.0f, 0.0f, 1.0f}},
  }};
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const double y = 584.0 + 28.0 * static_cast<double>(i);
    list.addLine(V(28, y, 0), V(60, y, 0), legend[i].second, 3.0f);
    list.addText(V(70, y, 0), legend[i].first, {1, 1, 1, 1}, 14.0f, TextAnchor::Left);
  }
  list.addDisc(V(44, 670, 0), 8.0, {1.0f, 0.5f, 0.0f, 1.0f});
  list.addDisc(V(44, 670, 0), 12.0, {1.0f, 1.0f, 1.0f, 1.0f}, false, 1.0f);
  list.addCone(V(1200, 640, 0), -std::numbers::pi / 2, 0.4, 60.0, {0.8f, 0.2f, 1.0f, 0.6f});
  list.addText(V(70, 670, 0), "owner", {1, 1, 1, 1}, 14.0f, TextAnchor::Left, true);
  list.addText(V(1264, 704, 0), "bottom-right", {1, 1, 1, 1}, 12.0f, TextAnchor::BottomRight);
  return list;
}

DrawList busyOverlays(const Frame& frame, double phase) {
  DrawList list;
  list.setSpace(Space::World);
  for (const Player& p : frame.players) {  // 22 x 10 = 220 world primitives
    const V at(p.pos_m.x(), p.pos_m.y(), 0.0);
    const double a = phase + p.id.unum;
    list.setSource(Source{p.id.unum, static_cast<int>(p.id.side), "bench"});
    list.setLayer(1);
    list.addDisc(at, 1.0, {0.2f, 0.4f, 1.0f, 0.15f});
    list.addDisc(at, 0.6, {1.0f, 1.0f, 1.0f, 0.8f}, false, 1.0f);
    list.addCone(at, a, 0.3, 3.0, {1.0f, 0.8f, 0.1f, 0.25f});
    list.setLayer(2);
    list.addLine(at, V(frame.ball.pos_m.x(), frame.ball.pos_m.y(), 0), {0.1f, 1.0f, 0.3f, 0.7f},
                 2.0f);
    list.addLine(at, at + V(std::cos(a), std::sin(a), 0) * 2.0, {1.0f, 0.3f, 0.1f, 0.9f}, 1.0f);
    list.addPolyline({at, at + V(1, 0.5, 0), at + V(2, 0.6, 0), at + V(3, 0.4, 0)},
                     {1.0f, 1.0f, 0.0f, 0.8f}, 1.5f);
    list.addConvexPolyFilled(
        {at + V(-0.3, -0.3, 0), at + V(0.3, -0.3, 0), at + V(0.3, 0.3, 0), at + V(-0.3, 0.3, 0)},
        {1.0f, 0.0f, 1.0f, 0.2f});
    list.addDisc(at + V(std::cos(a) * 2, std::sin(a) * 2, 0), 0.15, {1, 0.5f, 0, 0.9f});
    list.addLine(at, at + V(0, 0, 1.0), {1, 1, 1, 0.6f}, 1.0f);
    list.addText(at + V(0, 0, 0.8), "r" + std::to_string(p.id.unum), {1, 1, 1, 1}, 12.0f,
                 TextAnchor::Bottom);
  }
  list.setSpace(Space::Screen);  // a legend: 30 more
  list.setLayer(5);
  for (int i = 0; i < 10; ++i) {
    const double y = 500.0 + 20.0 * i;
    list.addLine(V(20, y, 0), V(50, y, 0), {1, 1, 0, 1}, 3.0f);
    list.addDisc(V(60, y, 0), 5.0, {0, 1, 1, 1});
    list.addText(V(72, y, 0), "legend entry " + std::to_string(i), {1, 1, 1, 1}, 13.0f,
                 TextAnchor::Left);
  }
  return list;
}

RenderOptions testRenderOptions(CameraKind camera) {
  RenderOptions options;
  options.width = 1280;
  options.height = 720;
  options.camera = camera;
  options.assetDir = SCORPIUS_ASSET_DIR;
  return options;
}

std::unique_ptr<Renderer> makeTestRenderer(CameraKind camera, bool cpuScreen, int width,
                                           int height) {
  RenderOptions options = testRenderOptions(camera);
  options.cpuScreenOverlays = cpuScreen;
  options.width = width;
  options.height = height;
  auto renderer = Renderer::create(options);
  if (!renderer) {
    std::fprintf(stderr, "makeTestRenderer: %s\n", renderer.error().message.c_str());
    return nullptr;
  }
  return std::move(*renderer);
}

Image patternedImage(int width, int height, std::uint8_t alpha) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.rgba.data() + image.pixelOffset(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7 + y);
      p[1] = static_cast<std::uint8_t>(y * 5 + x / 3);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 3);
      p[3] = alpha;
    }
  }
  return image;
}

}  // namespace scorpius::render::testing
