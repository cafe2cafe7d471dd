#pragma once
// Chart: a 2-D plot area on a PngCanvas mapping data coordinates to pixels, with axes, ticks,
// labels, curves and a legend.

#include <functional>
#include <string>
#include <vector>

#include "png_canvas.h"

namespace scorpius::agent::plot {

struct ChartFrame {
  int left_px = 70, top_px = 60, width_px = 600, height_px = 300;  // plot area on the canvas
  double xmin = 0.0, xmax = 1.0, ymin = 0.0, ymax = 1.0;
  double xtick = 0.1, ytick = 0.1;
  std::string title, xlabel, ylabel;
  // Bar charts: when set, the x axis names category i under the middle of [xmin + i, xmin + i + 1]
  // instead of numbering the ticks (the numbers would sit on the bars' boundaries).
  std::vector<std::string> xcategories;
};

struct LegendItem {
  std::string label;
  Rgb colour;
};

class Chart {
 public:
  Chart(PngCanvas& canvas, ChartFrame frame) : c_(canvas), f_(std::move(frame)) {}

  [[nodiscard]] double px(double x) const;
  [[nodiscard]] double py(double y) const;
  [[nodiscard]] const ChartFrame& frame() const { return f_; }

  void axes();  // grid, ticks with numbers, axis labels, title
  void curve(const std::function<double(double)>& f, Rgb colour, int width_px = 3,
             int samples = 1200);
  void verticalMarker(double x, Rgb colour);
  void legend(const std::vector<LegendItem>& items);  // right of the plot area, at its top
  void rect(double x0, double y0, double x1, double y1, Rgb colour, int width_px = 2);
  void dot(double x, double y, Rgb colour, int radius_px = 4);
  // Fills the plot area pixel by pixel with colour(column, row, x, y), row 0 at the top.
  void heat(const std::function<Rgb(int, int, double, double)>& colour);

 private:
  PngCanvas& c_;
  ChartFrame f_;
};

// Distinct colours for up to six curves (colour-blind friendly, Okabe-Ito).
Rgb seriesColour(int i);
// Blue -> yellow colour map for t in [0, 1] (viridis-like, five stops).
Rgb colourMap(double t);

}  // namespace scorpius::agent::plot
