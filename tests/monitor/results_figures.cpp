// results_figures RUN_DIR OUT_DIR [SWEEP_RUN_DIR...]: the charts of docs/results.md from
// tournament runs' matches.json (scorpius against baseline), drawn with the plotter of the
// fuzzy figures:
//   results_strategy_sections.png  team A's strategy share in each ball section (stacked bars)
//   results_pass_types.png         passes kicked and completed per type and team, with rates
//   results_catch_margin_sweep.png the goal difference with its 95% interval and the goals a
//                                  match at each catch margin of the sweep (when given)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "chart.h"
#include "monitor/tournament_report.h"
#include "monitor/tournament_summary.h"
#include "png_canvas.h"

namespace scorpius::cli {
namespace {

using agent::plot::Chart;
using agent::plot::ChartFrame;
using agent::plot::PngCanvas;
using agent::plot::Rgb;

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{40, 40, 40};
constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Fills a bar between data coordinates (x0, y0) and (x1, y1).
void bar(PngCanvas& canvas, const Chart& chart, double x0, double y0, double x1, double y1,
         Rgb colour) {
  canvas.fillRect(static_cast<int>(chart.px(x0)), static_cast<int>(chart.py(y1)),
                  static_cast<int>(chart.px(x1)), static_cast<int>(chart.py(y0)), colour);
}

// The smallest 1, 2 or 5 times a power of ten that splits `range` into at most `count` steps.
double niceStep(double range, int count) {
  const double raw = range / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

std::string percent(double share) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * share);
  return buf;
}

Status strategyFigure(const TournamentResults& run, const std::string& path) {
  const TeamSummary a = summarize(run).a;
  ChartFrame f;
  f.xmin = 0;
  f.xmax = kBallSections;
  f.xtick = 1;
  f.ymin = 0;
  f.ymax = 1;
  f.ytick = 0.1;
  f.title = "Strategy time share per ball section: " + run.setup.teamA + ", " +
            std::to_string(run.matches.size()) + " matches";
  for (std::size_t sec = 0; sec < kBallSections; ++sec) {
    f.xcategories.push_back(std::to_string(sec + 1) + " (" + percent(a.sectionShare[sec]) + ")");
  }
  f.xlabel = "ball section (share of match time): 1 = own goal line .. 5 = opponent's goal line";
  f.ylabel = "share of player decisions";
  PngCanvas canvas(f.left_px + f.width_px + 200, f.top_px + f.height_px + 60, kWhite, kFont);
  Chart chart(canvas, f);
  chart.axes();
  std::vector<agent::plot::LegendItem> legend;
  for (int k = kStrategies - 1; k >= 0; --k) {
    legend.push_back({kStrategyNames[static_cast<std::size_t>(k)], agent::plot::seriesColour(k)});
  }
  for (std::size_t sec = 0; sec < kBallSections; ++sec) {
    double y = 0.0;
    for (std::size_t k = 0; k < kStrategies; ++k) {
      const double h = a.strategyShareBySection[sec][k];
      if (h > 0.0) {
        bar(canvas, chart, sec + 0.15, y, sec + 0.85, y + h,
            agent::plot::seriesColour(static_cast<int>(k)));
      }
      y += h;
    }
  }
  chart.legend(legend);
  return canvas.writePng(path);
}

Status passFigure(const TournamentResults& run, const std::string& path) {
  const TournamentSummary s = summarize(run);
  int most = 1;
  for (const TeamSummary* t : {&s.a, &s.b}) {
    for (int n : t->passes) most = std::max(most, n);
  }
  ChartFrame f;
  f.xmin = 0;
  f.xmax = kPassTypes;
  f.xtick = 1;
  f.ymin = 0;
  f.ytick = std::max(1.0, niceStep(1.15 * most, 10));
  f.ymax = f.ytick * std::ceil(1.15 * most / f.ytick);
  f.xcategories = {"secure", "normal", "risky"};
  f.title = "Passes by type: kicked (light) and completed (dark)";
  f.xlabel = "pass type; bars: " + run.setup.teamA + " left, " + run.setup.teamB + " right";
  f.ylabel = "passes over " + std::to_string(run.matches.size()) + " matches";
  PngCanvas canvas(f.left_px + f.width_px + 240, f.top_px + f.height_px + 60, kWhite, kFont);
  Chart chart(canvas, f);
  chart.axes();
  const std::array<Rgb, 2> dark = {agent::plot::seriesColour(0), agent::plot::seriesColour(1)};
  const std::array<Rgb, 2> light = {Rgb{170, 200, 235}, Rgb{245, 200, 150}};
  for (std::size_t i = 0; i < kPassTypes; ++i) {
    for (std::size_t team = 0; team < 2; ++team) {
      const TeamSummary& t = team == 0 ? s.a : s.b;
      const double x0 = i + 0.1 + 0.4 * team;
      bar(canvas, chart, x0, 0, x0 + 0.35, t.passes[i], light[team]);
      bar(canvas, chart, x0, 0, x0 + 0.35, t.passesCompleted[i], dark[team]);
      const std::string rate =
          t.passes[i] == 0 ? "-" : percent(1.0 * t.passesCompleted[i] / t.passes[i]);
      canvas.text(static_cast<int>(chart.px(x0 + 0.05)),
                  static_cast<int>(chart.py(t.passes[i])) - 4, rate, 12, kInk);
    }
  }
  chart.legend({{run.setup.teamA + " completed", dark[0]},
                {run.setup.teamA + " kicked", light[0]},
                {run.setup.teamB + " completed", dark[1]},
                {run.setup.teamB + " kicked", light[1]}});
  return canvas.writePng(path);
}

// One run per catch margin: its goal difference with the 95% interval, labelled with its goals
// a match (what chose the goal-rate profile), beside the paper's +2.0 and its 3.2 goals.
Status sweepFigure(std::vector<std::pair<double, TournamentResults>> runs,
                   const std::string& path) {
  std::sort(runs.begin(), runs.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  ChartFrame f;
  f.width_px = 760;
  f.xmin = 0;
  f.xmax = std::max(0.8, runs.back().first);
  f.xtick = 0.1;
  // The axis holds every interval and, half a goal beyond it, the label above or below it.
  double lowest = -1.0;
  double highest = 2.0;
  for (const auto& [margin, run] : runs) {
    const TournamentSummary s = summarize(run);
    lowest = std::min(lowest, s.goalDifference.low());
    highest = std::max(highest, s.goalDifference.high());
  }
  f.ymin = std::floor((lowest - 0.5) * 2.0) / 2.0;
  f.ymax = std::ceil((highest + 0.5) * 2.0) / 2.0;
  f.ytick = 0.5;
  f.title = "Goal difference by the goalie's catch margin: scorpius - baseline, " +
            std::to_string(runs.front().second.matches.size()) + " matches a margin";
  f.xlabel = "catch margin (m); catch reach = 0.262 m + margin; label: goals a match (A + B)";
  f.ylabel = "goal difference a match, 95% interval";
  PngCanvas canvas(f.left_px + f.width_px + 250, f.top_px + f.height_px + 60, kWhite, kFont);
  Chart chart(canvas, f);
  chart.axes();
  const Rgb ours = agent::plot::seriesColour(0), paper = agent::plot::seriesColour(1);
  chart.curve([](double) { return 0.0; }, kInk, 1, 2);
  chart.curve([](double) { return 2.0; }, paper, 2, 2);
  chart.verticalMarker(0.2, agent::plot::seriesColour(2));
  constexpr int kLabelPx = 12;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& [margin, run] = runs[i];
    const TournamentSummary s = summarize(run);
    const double low = std::max(f.ymin, s.goalDifference.low());
    const double high = std::min(f.ymax, s.goalDifference.high());
    canvas.line(chart.px(margin), chart.py(low), chart.px(margin), chart.py(high), ours, 2);
    chart.dot(margin, s.goalDifference.mean, ours, 5);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", s.goalsFor.mean + s.goalsAgainst.mean);
    // Above the interval and below it in turn: the small margins' points stand close together.
    const int x = static_cast<int>(chart.px(margin)) - canvas.textWidth(label, kLabelPx) / 2;
    const int y = i % 2 == 0 ? static_cast<int>(chart.py(high)) - 6
                             : static_cast<int>(chart.py(low)) + kLabelPx + 4;
    canvas.text(x, y, label, kLabelPx, kInk);
  }
  chart.legend({{"mean and 95% interval", ours},
                {"the paper: +2.0 (3.2 goals)", paper},
                {"goal-rate profile: 0.2 m", agent::plot::seriesColour(2)}});
  return canvas.writePng(path);
}

Result<TournamentResults> readRun(const std::string& dir) {
  auto results = readResultsFile(dir);
  if (results && results->matches.empty()) return Error{dir + "/matches.json: no matches"};
  return results;
}

int run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: results_figures RUN_DIR OUT_DIR [SWEEP_RUN_DIR...]\n");
    return 2;
  }
  auto results = readRun(argv[1]);
  if (!results) {
    std::fprintf(stderr, "results_figures: %s\n", results.error().message.c_str());
    return 1;
  }
  std::vector<std::pair<double, TournamentResults>> sweep;
  for (int i = 3; i < argc; ++i) {
    auto r = readRun(argv[i]);
    const auto margin = r ? sweepMargin(r->setup.profile) : std::nullopt;
    if (!r || !margin) {
      std::fprintf(stderr, "results_figures: %s\n",
                   r ? (std::string(argv[i]) + ": profile '" + r->setup.profile +
                        "' is not a sweep profile (embedded-margin-M)")
                           .c_str()
                     : r.error().message.c_str());
      return 1;
    }
    sweep.emplace_back(*margin, std::move(*r));
  }
  const std::string out = argv[2];
  std::vector<Status> written = {strategyFigure(*results, out + "/results_strategy_sections.png"),
                                 passFigure(*results, out + "/results_pass_types.png")};
  if (!sweep.empty()) {
    written.push_back(sweepFigure(std::move(sweep), out + "/results_catch_margin_sweep.png"));
  }
  for (const Status& s : written) {
    if (!s) {
      std::fprintf(stderr, "results_figures: %s\n", s.error().message.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace scorpius::cli

int main(int argc, char** argv) {
  return scorpius::cli::run(argc, argv);
}
