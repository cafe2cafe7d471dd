// buildOverlays as data: layers, filters, focus and sources select the right commands; the
// theme file equals the built-in default; the function is pure.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <variant>

#include "overlay_scene.h"
#include "overlays/ball_path_history.h"
#include "overlays/build_overlays.h"

namespace scorpius::overlays::testing {
namespace {

using render::DrawCmd;

std::vector<DrawCmd> build(const OverlayOptions& options) {
  const auto traces = overlayTraces();
  return buildOverlays(overlayFrame(), traces, RoboVizScene{}, options, defaultTheme()).commands();
}

std::set<std::uint16_t> layersOf(const std::vector<DrawCmd>& cmds) {
  std::set<std::uint16_t> out;
  for (const auto& c : cmds) out.insert(c.layer);
  return out;
}

std::size_t countCheck(const std::vector<DrawCmd>& cmds, std::string_view check) {
  return static_cast<std::size_t>(std::count_if(
      cmds.begin(), cmds.end(), [&](const DrawCmd& c) { return c.source.check == check; }));
}

TEST(Layers, ParseNamesFromTheCommandLine) {
  auto set = parseLayers("strategy,areas,passes");
  ASSERT_TRUE(set.ok());
  EXPECT_TRUE(set->has(Layer::Passes));
  EXPECT_FALSE(set->has(Layer::Shoot));
  EXPECT_EQ(*parseLayers("all"), LayerSet::all());
  auto bad = parseLayers("areas,pases");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("--overlays:7: unknown layer 'pases'", 0), 0U)
      << bad.error().message;
}

TEST(Layers, ParseFocus) {
  auto any = parseFocus("7");
  ASSERT_TRUE(any.ok());
  EXPECT_EQ(any->unum, 7);
  EXPECT_EQ(any->side, Side::Unknown);
  EXPECT_EQ(parseFocus("R11")->side, Side::Right);
  EXPECT_FALSE(parseFocus("12").ok());
  EXPECT_FALSE(parseFocus("L").ok());
  EXPECT_FALSE(parseFocus("7x").ok());
}

TEST(BuildOverlays, EachLayerAloneEmitsOnlyItsLayer) {
  for (const Layer layer : kAllLayers) {
    if (layer == Layer::RoboViz || layer == Layer::Focus) continue;  // need a scene / a focus
    OverlayOptions o;
    o.layers = LayerSet::only(layer);
    const auto cmds = build(o);
    EXPECT_FALSE(cmds.empty()) << layerName(layer);
    EXPECT_EQ(layersOf(cmds), std::set<std::uint16_t>{static_cast<std::uint16_t>(layer)})
        << layerName(layer);
  }
}

TEST(BuildOverlays, PassCandidatesCarryTheirReceiverAndType) {
  OverlayOptions o;
  o.layers = LayerSet::only(Layer::Passes);
  const auto cmds = build(o);
  const Theme theme = defaultTheme();
  // Four candidates of left #10, three commands each; the chosen one to #7 adds three more.
  for (const char* check : {"pass:7", "pass:11", "pass:9", "pass:8"})
    EXPECT_EQ(countCheck(cmds, check), 3U);
  EXPECT_EQ(countCheck(cmds, "pass-chosen:7"), 3U);
  for (const DrawCmd& c : cmds) {
    EXPECT_EQ(c.source.playerUnum, 10);
    EXPECT_EQ(c.source.side, static_cast<int>(Side::Left));
    if (c.source.check == "pass:11" && std::holds_alternative<render::Cone>(c.shape)) {
      const auto& cone = std::get<render::Cone>(c.shape);
      EXPECT_DOUBLE_EQ(cone.halfAngle_rad, 0.16);  // the Max Pass Error
      EXPECT_EQ(c.rgba.r, theme[ThemeColour::PassNormal].r);
    }
    if (c.source.check == "pass:9" && std::holds_alternative<render::Text>(c.shape)) {
      EXPECT_EQ(std::get<render::Text>(c.shape).text, "x Intercepted");  // refused, with reason
      EXPECT_EQ(c.rgba.r, theme[ThemeColour::Refused].r);
    }
    if (c.source.check == "pass:7" && std::holds_alternative<render::Text>(c.shape)) {
      EXPECT_EQ(std::get<render::Text>(c.shape).text, "Secure r0.08 t1 0.42 t2 1.35");
    }
  }
}

TEST(BuildOverlays, ShootDribbleBallPathShowTheDecision) {
  OverlayOptions o;
  o.layers = LayerSet::none().with(Layer::Shoot).with(Layer::Dribble).with(Layer::BallPath);
  o.actualBallPath = overlayActualPath();
  const auto cmds = build(o);
  EXPECT_EQ(countCheck(cmds, "shoot-chosen:3"), 3U);
  for (const auto& c : cmds) {
    if (c.source.check == "shoot-chosen:3" && std::holds_alternative<render::Text>(c.shape)) {
      EXPECT_EQ(std::get<render::Text>(c.shape).text, "+0.41");
    }
  }
  EXPECT_EQ(countCheck(cmds, "dribble-opponent"), 1U);    // right #7 inside the cone
  EXPECT_EQ(countCheck(cmds, "ballpath-tick"), 7U + 1U);  // 1.6 s: 7 ticks and the 1.0 s label
  EXPECT_EQ(countCheck(cmds, "ballpath-actual"), 1U);
}

TEST(BuildOverlays, FiltersByTeamPlayerAndFocus) {
  OverlayOptions left;
  left.showRight = false;
  for (const auto& c : build(left)) EXPECT_NE(c.source.side, static_cast<int>(Side::Right));

  OverlayOptions players;
  players.players = {4};
  players.layers = LayerSet::only(Layer::Areas).with(Layer::Marking);
  std::set<int> unums;
  for (const auto& c : build(players)) unums.insert(c.source.playerUnum);
  EXPECT_EQ(unums, std::set<int>{4});

  OverlayOptions focus;
  focus.focusUnum = 10;
  focus.focusSide = Side::Left;
  const auto cmds = build(focus);
  EXPECT_GT(countCheck(cmds, "focus"), 5U);
  for (const auto& c : cmds) {
    if (c.source.playerUnum != 0) {
      EXPECT_EQ(c.source.playerUnum, 10) << c.source.check;
      EXPECT_EQ(c.source.side, static_cast<int>(Side::Left)) << c.source.check;
    }
  }
  EXPECT_GT(countCheck(cmds, "pass:7"), 0U);  // the focused player's full state
}

TEST(BuildOverlays, IsPure) {
  OverlayOptions o;
  o.actualBallPath = overlayActualPath();
  const auto a = build(o), b = build(o);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].layer, b[i].layer);
    EXPECT_EQ(a[i].rgba, b[i].rgba);
    EXPECT_EQ(a[i].source.check, b[i].source.check);
    EXPECT_EQ(a[i].shape.index(), b[i].shape.index());
  }
}

// The screen panels (strategy and ownership per team, legend, focus) of every frame size stay
// inside the frame, apart from each other, and hold their text.
TEST(BuildOverlays, ScreenPanelsNeverOverlapAtAnyFrameSize) {
  struct Box {
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    [[nodiscard]] double area() const { return (x1 - x0) * (y1 - y0); }
  };
  for (const auto& [w, h, focus] : {std::tuple{640, 360, 0}, std::tuple{640, 360, 10},
                                    std::tuple{960, 540, 10}, std::tuple{1280, 720, 10}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " focus " + std::to_string(focus));
    OverlayOptions o;
    o.viewportWidth = w;
    o.viewportHeight = h;
    o.focusUnum = focus;
    o.focusSide = Side::Left;
    std::map<std::pair<std::string, int>, Box> panels;  // the largest fill of each group
    for (const DrawCmd& c : build(o)) {
      const auto* poly = std::get_if<render::ConvexPolyFilled>(&c.shape);
      if (c.space != render::Space::Screen || poly == nullptr) continue;
      Box b;
      for (const auto& p : poly->points) {
        b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()),
             std::max(b.y1, p.y())};
      }
      const auto key = std::make_pair(c.source.check, c.source.side);
      if (b.area() > panels[key].area() || !panels.contains(key)) panels[key] = b;
    }
    // Focus on L10 keeps the left team: strategy, ownership, legend and focus.
    ASSERT_EQ(panels.size(), focus == 0 ? 5U : 4U);
    for (const auto& [key, b] : panels) {
      EXPECT_GE(b.x0, 0.0) << key.first;
      EXPECT_GE(b.y0, 0.0) << key.first;
      EXPECT_LE(b.x1, w) << key.first;
      EXPECT_LE(b.y1, h) << key.first;
      for (const auto& [other, c] : panels) {
        if (other == key) continue;
        const bool apart = b.x1 <= c.x0 || c.x1 <= b.x0 || b.y1 <= c.y0 || c.y1 <= b.y0;
        EXPECT_TRUE(apart) << key.first << " " << key.second << " overlaps " << other.first;
      }
    }
  }
}

TEST(Theme, FileEqualsTheBuiltInDefault) {
  auto theme = loadTheme(std::filesystem::path(SCORPIUS_ASSET_DIR) / "themes" / "default.json");
  ASSERT_TRUE(theme.ok()) << theme.error().message;
  EXPECT_EQ(*theme, defaultTheme());
  auto bad = parseTheme("{\"version\": 1,\n \"colours\": {\"pass_secure\": [0.2, 1.0, 2.0, 1]}}",
                        "t.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "t.json:2:43: colour channel outside 0..1, found ','");
  EXPECT_FALSE(parseTheme("{\"colours\": {\"pass_secur\": [0, 0, 0, 1]}}", "t").ok());
  EXPECT_FALSE(loadTheme("/nonexistent/theme.json").ok());
}

TEST(BallPathHistory, GivesThePathAfterATime) {
  BallPathHistory history;
  Frame f = overlayFrame();
  for (int k = 0; k <= 10; ++k) {
    f.game.time_s = 10.0 + 0.1 * k;
    f.ball.pos_m = Eigen::Vector3d(k, 0, 0.042);
    history.add(f);
  }
  const auto path = history.pathAfter(10.25, 0.3);
  ASSERT_EQ(path.size(), 4U);  // the interpolated start and frames at 10.3, 10.4, 10.5
  EXPECT_NEAR(path[0].x(), 2.5, 1e-9);
  EXPECT_NEAR(path[3].x(), 5.0, 1e-9);
  f.game.time_s = 3.0;  // a replay jumped back
  history.add(f);
  EXPECT_EQ(history.size(), 1U);
}

}  // namespace
}  // namespace scorpius::overlays::testing
