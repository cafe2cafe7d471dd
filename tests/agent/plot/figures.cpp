#include "figures.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "agent/strategy/formation.h"
#include "agent/strategy/strategic_area.h"

namespace scorpius::agent::plot {

namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{40, 40, 40};

// A vertical colour bar right of `f` labelled lo..hi.
void colourBar(PngCanvas& c, const ChartFrame& f, double lo, double hi, const std::string& label) {
  const int x0 = f.left_px + f.width_px + 14;
  for (int j = 0; j < f.height_px; ++j) {
    const Rgb col = colourMap(1.0 - static_cast<double>(j) / (f.height_px - 1));
    c.fillRect(x0, f.top_px + j, x0 + 16, f.top_px + j, col);
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", hi);
  c.text(x0 + 20, f.top_px + 10, buf, 13, kInk);
  std::snprintf(buf, sizeof buf, "%.2f", lo);
  c.text(x0 + 20, f.top_px + f.height_px, buf, 13, kInk);
  c.text(x0 - 4, f.top_px - 8, label, 13, kInk);
}

ChartFrame passFrame(int left, const std::string& title) {
  ChartFrame f;
  f.left_px = left;
  f.top_px = 64;
  f.width_px = 520;
  f.height_px = 300;
  f.xmin = -15;
  f.xmax = 15;
  f.xtick = 5;
  f.ymin = 0;
  f.ymax = 6;
  f.ytick = 1;
  f.title = title;
  f.xlabel = "BallPosition: ball x (m)";
  f.ylabel = "ReceiverSituation (m)";
  return f;
}

// A curve figure over the ball's x in the team frame (own goal at -15), 640 px wide.
ChartFrame ballXFrame(double ymax, double ytick, const std::string& title,
                      const std::string& ylabel) {
  ChartFrame f;
  f.width_px = 640;
  f.xmin = -15;
  f.xmax = 15;
  f.xtick = 2.5;
  f.ymin = 0;
  f.ymax = ymax;
  f.ytick = ytick;
  f.title = title;
  f.xlabel = "ball x in the team frame (m), own goal at -15";
  f.ylabel = ylabel;
  return f;
}

}  // namespace

Status passSurfaceFigure(const FigureContext& ctx, PassTypeEngine& pass, const std::string& file) {
  PngCanvas canvas(1380, 434, kWhite, ctx.fontPath);
  // Left: MaxAllowedPassError. Right: the crisp PassType, with the type boundaries in white.
  const ChartFrame left = passFrame(70, "Fig. 6  MaxAllowedPassError (m)");
  const ChartFrame right = passFrame(770, "PassType (0 Secure, 1 Normal, 2 Risky)");
  Chart a(canvas, left), b(canvas, right);
  constexpr double kErrLo = 0.3, kErrHi = 1.6;
  // One fuzzylite inference per pixel centre, shared by both panels.
  std::vector<PassTypeDecision> grid;
  grid.reserve(static_cast<std::size_t>(left.width_px) * left.height_px);
  a.heat([&](int, int, double x, double r) {
    grid.push_back(pass.infer({x, r}));
    return colourMap((grid.back().maxAllowedPassError_m - kErrLo) / (kErrHi - kErrLo));
  });
  auto cell = [&](int i, int j) -> const PassTypeDecision& {
    return grid[static_cast<std::size_t>(j) * right.width_px + i];
  };
  b.heat([&](int i, int j, double, double) {
    const PassTypeDecision& d = cell(i, j);
    // Thin white lines where the rounded type changes to the next pixel right or below.
    const bool edge = (i + 1 < right.width_px && cell(i + 1, j).type != d.type) ||
                      (j + 1 < right.height_px && cell(i, j + 1).type != d.type);
    return edge ? kWhite : colourMap(d.passTypeValue / 2.0);
  });
  a.axes();
  b.axes();
  colourBar(canvas, left, kErrLo, kErrHi, "m");
  colourBar(canvas, right, 0.0, 2.0, "type");
  return canvas.writePng(ctx.outDir + "/" + file);
}

Status strategyCurveFigure(const FigureContext& ctx, StrategyEngine& strategy,
                           const std::string& file) {
  const ChartFrame f =
      ballXFrame(3.5, 0.5, "Strategy against ball position, per ball ownership (paper IV.B)",
                 "Strategy: 0 Danger  1 Careful  2 Attack  3 GoodToGoal");
  const int legendSpace = 290;
  PngCanvas canvas(f.left_px + f.width_px + legendSpace, f.top_px + f.height_px + 60, kWhite,
                   ctx.fontPath);
  Chart chart(canvas, f);
  chart.axes();
  for (double boundary : {-7.5, 0.0, 7.5}) chart.verticalMarker(boundary, {150, 150, 150});
  const std::array<std::pair<BallOwnership, const char*>, 3> owners{
      {{BallOwnership::Theirs, "theirs (0): ball seen 3 m back"},
       {BallOwnership::Unknown, "undetermined (-1)"},
       {BallOwnership::Ours, "ours (1): ball seen 2 m forward"}}};
  std::vector<LegendItem> legend;
  for (std::size_t i = 0; i < owners.size(); ++i) {
    const Rgb colour = seriesColour(static_cast<int>(i));
    chart.curve([&](double x) { return strategy.infer(x, owners[i].first).value; }, colour);
    legend.push_back({owners[i].second, colour});
  }
  chart.legend(legend);
  return canvas.writePng(ctx.outDir + "/" + file);
}

Status positioningFigure(const FigureContext& ctx, PositioningEngine& positioning,
                         const std::string& file) {
  const ChartFrame f =
      ballXFrame(10, 1, "Fig. 9  distance kept to the ball, per role (half back bold)",
                 "distance to the ball (m)");
  const int legendSpace = 150;
  PngCanvas canvas(f.left_px + f.width_px + legendSpace, f.top_px + f.height_px + 60, kWhite,
                   ctx.fontPath);
  Chart chart(canvas, f);
  chart.axes();
  std::vector<LegendItem> legend;
  for (std::size_t r = 0; r < kRoleNames.size(); ++r) {
    const Rgb colour = seriesColour(static_cast<int>(r));
    const int width = static_cast<Role>(r) == Role::HalfBack ? 5 : 2;
    chart.curve([&](double x) { return positioning.infer(x).byRole_m[r]; }, colour, width);
    legend.push_back({std::string(kRoleNames[r]), colour});
  }
  chart.legend(legend);
  return canvas.writePng(ctx.outDir + "/" + file);
}

Status formationFigure(const FigureContext& ctx, const std::string& formationPath,
                       StrategyEngine& strategy, const std::string& file) {
  Result<Formation> formation = loadFormation(formationPath);
  if (!formation) return formation.error();
  // Three panels: the ball deep in our half, at the centre, deep in theirs (our ball).
  const std::array<Eigen::Vector2d, 3> balls{{{-11.0, -4.0}, {0.0, 0.0}, {11.0, 4.0}}};
  PngCanvas canvas(3 * 450 + 20, 390, kWhite, ctx.fontPath);
  for (std::size_t p = 0; p < balls.size(); ++p) {
    const StrategyDecision d = strategy.infer(balls[p].x(), BallOwnership::Ours);
    ChartFrame f;
    f.left_px = 40 + static_cast<int>(p) * 450;
    f.top_px = 50;
    f.width_px = 390;
    f.height_px = 260;
    f.xmin = -15;
    f.xmax = 15;
    f.xtick = 5;
    f.ymin = -10;
    f.ymax = 10;
    f.ytick = 5;
    char title[96];
    const double shown = std::abs(d.value) < 0.005 ? 0.0 : d.value;  // no "-0.00"
    std::snprintf(title, sizeof title, "%s  our ball (%.0f, %.0f): %s %.2f",
                  formation->name.c_str(), balls[p].x(), balls[p].y(),
                  std::string(strategyName(d.strategy)).c_str(), shown);
    f.title = title;
    f.xlabel = "x (m), attacking +x";
    Chart chart(canvas, f);
    chart.heat([](int, int, double, double) { return Rgb{236, 246, 236}; });
    chart.axes();
    for (std::uint8_t u = 1; u <= 11; ++u) {
      const ShiftedArea a = strategicArea(*formation, u, d.value, balls[p]);
      const Rgb colour = seriesColour(static_cast<int>(formation->slot(u).role));
      chart.rect(a.area.min_m.x(), a.area.min_m.y(), a.area.max_m.x(), a.area.max_m.y(), colour, 2);
      chart.dot(a.home_m.x(), a.home_m.y(), colour, 4);
    }
    chart.dot(balls[p].x(), balls[p].y(), kInk, 6);
  }
  // The panel titles are centred over each panel by Chart::axes; the legend goes below.
  int x = 40;
  for (std::size_t r = 0; r < kRoleNames.size(); ++r) {
    canvas.line(x, 372, x + 24, 372, seriesColour(static_cast<int>(r)), 4);
    x += 30 + canvas.text(x + 30, 377, std::string(kRoleNames[r]), 14, kInk) + 20;
  }
  canvas.text(x + 10, 377, "rectangle: strategic area, dot: home position, black: ball", 14, kInk);
  return canvas.writePng(ctx.outDir + "/" + file);
}

}  // namespace scorpius::agent::plot
