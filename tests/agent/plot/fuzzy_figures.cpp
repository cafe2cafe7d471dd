// agent_fuzzy_figures <out-dir>: renders the membership functions and input/output
// relationships of assets/fuzzy/*.fll (the paper's Figs. 5, 6, 8, 9) and the formations'
// strategic areas as PNG, straight from the rule bases and formation files the team loads.
// docs/figures/ holds its output; docs/fuzzy.md and docs/formations.md explain it.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "agent/fuzzy/pass_type_engine.h"
#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"
#include "figures.h"

namespace scorpius::agent::plot {
namespace {

// One plot of every spec term of one variable: input (isInput) or output `var`.
Status termsFigure(const FigureContext& ctx, FuzzyEngine& e, bool isInput, std::size_t var,
                   ChartFrame frame, const std::string& file) {
  PngCanvas canvas(frame.left_px + frame.width_px + 170, frame.top_px + frame.height_px + 60,
                   {255, 255, 255}, ctx.fontPath);
  Chart chart(canvas, frame);
  chart.axes();
  const VariableSpec& spec = isInput ? e.spec().inputs[var] : e.spec().outputs[var];
  std::vector<LegendItem> legend;
  for (std::size_t t = 0; t < spec.terms.size(); ++t) {
    const Rgb colour = seriesColour(static_cast<int>(t));
    chart.curve(
        [&](double x) {
          return isInput ? e.inputTermMembership(var, t, x) : e.outputTermMembership(var, t, x);
        },
        colour);
    legend.push_back({spec.terms[t], colour});
  }
  chart.legend(legend);
  return canvas.writePng(ctx.outDir + "/" + file);
}

ChartFrame membershipFrame(std::string title, std::string xlabel, double xmin, double xmax,
                           double xtick) {
  ChartFrame f;
  f.title = std::move(title);
  f.xlabel = std::move(xlabel);
  f.ylabel = "membership";
  f.xmin = xmin;
  f.xmax = xmax;
  f.xtick = xtick;
  f.ymin = 0.0;
  f.ymax = 1.2;
  f.ytick = 0.2;
  return f;
}

Status passFigures(const FigureContext& ctx, PassTypeEngine& pass) {
  FuzzyEngine& e = pass.engine();
  if (Status s =
          termsFigure(ctx, e, true, 0,
                      membershipFrame("Fig. 5a  pass: BallPosition",
                                      "ball x in the team frame (m), own goal at -15", -15, 15, 5),
                      "fig5a_pass_ball_position.png");
      !s) {
    return s;
  }
  if (Status s = termsFigure(ctx, e, true, 1,
                             membershipFrame("Fig. 5b  pass: ReceiverSituation",
                                             "receiver to nearest opponent (m)", 0, 6, 1),
                             "fig5b_pass_receiver_situation.png");
      !s) {
    return s;
  }
  if (Status s = termsFigure(ctx, e, false, 0,
                             membershipFrame("pass: output PassType",
                                             "PassType (0 Secure, 1 Normal, 2 Risky)", -1, 3, 0.5),
                             "fig6a_pass_type_terms.png");
      !s) {
    return s;
  }
  if (Status s = termsFigure(ctx, e, false, 1,
                             membershipFrame("pass: output MaxAllowedPassError",
                                             "MaxAllowedPassError (m)", 0, 2, 0.25),
                             "fig6b_max_pass_error_terms.png");
      !s) {
    return s;
  }
  return passSurfaceFigure(ctx, pass, "fig6_pass_surface.png");
}

Status strategyFigures(const FigureContext& ctx, StrategyEngine& strategy) {
  FuzzyEngine& e = strategy.engine();
  if (Status s = termsFigure(
          ctx, e, false, 0,
          membershipFrame("Fig. 8a  output Strategy",
                          "Strategy (0 Danger, 1 Careful, 2 Attack, 3 GoodToGoal)", -1, 4, 0.5),
          "fig8a_strategy_output.png");
      !s) {
    return s;
  }
  if (Status s = termsFigure(
          ctx, e, true, 0,
          membershipFrame("Fig. 8b  input BallPosition (strategy, positioning)",
                          "ball x in the team frame (m), own goal at -15", -15, 15, 2.5),
          "fig8b_strategy_ball_position.png");
      !s) {
    return s;
  }
  return strategyCurveFigure(ctx, strategy, "fig8c_strategy_vs_ball.png");
}

}  // namespace
}  // namespace scorpius::agent::plot

int main(int argc, char** argv) {
  using namespace scorpius::agent;  // NOLINT: a program's main file, not a header
  if (argc != 2) {
    std::fprintf(stderr, "usage: agent_fuzzy_figures <out-dir>\n");
    return 2;
  }
  const std::string assets = SCORPIUS_ASSET_DIR;
  const plot::FigureContext ctx{argv[1], "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"};
  auto pass = PassTypeEngine::load(assets + "/fuzzy/pass_type.fll");
  auto strategy = StrategyEngine::load(assets + "/fuzzy/strategy.fll");
  auto positioning = PositioningEngine::load(assets + "/fuzzy/positioning.fll");
  for (const scorpius::Error* err :
       {pass.ok() ? nullptr : &pass.error(), strategy.ok() ? nullptr : &strategy.error(),
        positioning.ok() ? nullptr : &positioning.error()}) {
    if (err != nullptr) {
      std::fprintf(stderr, "agent_fuzzy_figures: %s\n", err->message.c_str());
      return 1;
    }
  }
  std::vector<scorpius::Status> results{
      plot::passFigures(ctx, *pass), plot::strategyFigures(ctx, *strategy),
      plot::positioningFigure(ctx, *positioning, "fig9_positioning.png")};
  for (const char* name : {"4_4_2", "4_3_3", "3_5_2"}) {
    results.push_back(plot::formationFigure(ctx, assets + "/formations/" + name + ".json",
                                            *strategy, std::string("formation_") + name + ".png"));
  }
  for (const scorpius::Status& s : results) {
    if (!s) {
      std::fprintf(stderr, "agent_fuzzy_figures: %s\n", s.error().message.c_str());
      return 1;
    }
  }
  std::printf("agent_fuzzy_figures: wrote %zu figure groups to %s\n", results.size(), argv[1]);
  return 0;
}
