#include "chart.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace scorpius::agent::plot {

namespace {
constexpr Rgb kAxis{40, 40, 40};
constexpr Rgb kGrid{225, 225, 225};
constexpr int kFont = 14;

std::string number(double v) {
  char buf[32];
  const double r = std::round(v);
  if (std::abs(v - r) < 1e-9) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f", v);
  }
  return buf;
}
}  // namespace

double Chart::px(double x) const {
  return f_.left_px + (x - f_.xmin) / (f_.xmax - f_.xmin) * f_.width_px;
}
double Chart::py(double y) const {
  return f_.top_px + f_.height_px - (y - f_.ymin) / (f_.ymax - f_.ymin) * f_.height_px;
}

void Chart::axes() {
  const int x0 = f_.left_px, y0 = f_.top_px, x1 = x0 + f_.width_px, y1 = y0 + f_.height_px;
  const int nx = static_cast<int>(std::floor((f_.xmax - f_.xmin) / f_.xtick + 1e-9));
  for (int i = 0; i <= nx; ++i) {
    const double x = f_.xmin + i * f_.xtick;
    c_.line(px(x), y0, px(x), y1, kGrid);
    c_.line(px(x), y1, px(x), y1 + 5, kAxis);
    if (!f_.xcategories.empty()) continue;
    const std::string s = number(x);
    c_.text(static_cast<int>(px(x)) - c_.textWidth(s, kFont) / 2, y1 + 20, s, kFont, kAxis);
  }
  for (std::size_t i = 0; i < f_.xcategories.size(); ++i) {
    const std::string& s = f_.xcategories[i];
    const double middle = px(f_.xmin + static_cast<double>(i) + 0.5);
    c_.text(static_cast<int>(middle) - c_.textWidth(s, kFont) / 2, y1 + 20, s, kFont, kAxis);
  }
  const int ny = static_cast<int>(std::floor((f_.ymax - f_.ymin) / f_.ytick + 1e-9));
  for (int i = 0; i <= ny; ++i) {
    const double y = f_.ymin + i * f_.ytick;
    c_.line(x0, py(y), x1, py(y), kGrid);
    c_.line(x0 - 5, py(y), x0, py(y), kAxis);
    const std::string s = number(y);
    c_.text(x0 - 8 - c_.textWidth(s, kFont), static_cast<int>(py(y)) + 5, s, kFont, kAxis);
  }
  c_.line(x0, y0, x0, y1, kAxis, 2);
  c_.line(x0, y1, x1, y1, kAxis, 2);
  c_.text(x0 + (f_.width_px - c_.textWidth(f_.xlabel, kFont + 1)) / 2, y1 + 42, f_.xlabel,
          kFont + 1, kAxis);
  c_.text(x0, y1 - f_.height_px - 14, f_.ylabel, kFont + 1, kAxis);
  c_.text(x0 + (f_.width_px - c_.textWidth(f_.title, kFont + 3)) / 2, 22, f_.title, kFont + 3,
          kAxis);
}

void Chart::curve(const std::function<double(double)>& f, Rgb colour, int width_px, int samples) {
  double lastX = px(f_.xmin), lastY = py(f(f_.xmin));
  for (int i = 1; i <= samples; ++i) {
    const double x = f_.xmin + (f_.xmax - f_.xmin) * i / samples;
    const double X = px(x), Y = py(f(x));
    c_.line(lastX, lastY, X, Y, colour, width_px);
    lastX = X;
    lastY = Y;
  }
}

void Chart::verticalMarker(double x, Rgb colour) {
  for (int y = f_.top_px; y < f_.top_px + f_.height_px; y += 8) {
    c_.line(px(x), y, px(x), y + 4, colour);
  }
}

void Chart::legend(const std::vector<LegendItem>& items) {
  int w = 0;
  for (const LegendItem& it : items) w = std::max(w, c_.textWidth(it.label, kFont));
  const int boxW = w + 46, boxH = 22 * static_cast<int>(items.size()) + 8;
  const int x = f_.left_px + f_.width_px + 16, y = f_.top_px;
  c_.fillRect(x, y, x + boxW, y + boxH, {255, 255, 255});
  c_.line(x, y, x + boxW, y, kAxis);
  c_.line(x, y + boxH, x + boxW, y + boxH, kAxis);
  c_.line(x, y, x, y + boxH, kAxis);
  c_.line(x + boxW, y, x + boxW, y + boxH, kAxis);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const int ly = y + 16 + 22 * static_cast<int>(i);
    c_.line(x + 8, ly - 5, x + 32, ly - 5, items[i].colour, 4);
    c_.text(x + 38, ly, items[i].label, kFont, kAxis);
  }
}

void Chart::rect(double x0, double y0, double x1, double y1, Rgb colour, int width_px) {
  c_.line(px(x0), py(y0), px(x1), py(y0), colour, width_px);
  c_.line(px(x1), py(y0), px(x1), py(y1), colour, width_px);
  c_.line(px(x1), py(y1), px(x0), py(y1), colour, width_px);
  c_.line(px(x0), py(y1), px(x0), py(y0), colour, width_px);
}

void Chart::dot(double x, double y, Rgb colour, int radius_px) {
  const int cx = static_cast<int>(std::lround(px(x))), cy = static_cast<int>(std::lround(py(y)));
  for (int dy = -radius_px; dy <= radius_px; ++dy) {
    for (int dx = -radius_px; dx <= radius_px; ++dx) {
      if (dx * dx + dy * dy <= radius_px * radius_px) c_.set(cx + dx, cy + dy, colour);
    }
  }
}

void Chart::heat(const std::function<Rgb(int, int, double, double)>& colour) {
  for (int j = 0; j < f_.height_px; ++j) {
    const double y = f_.ymax - (j + 0.5) / f_.height_px * (f_.ymax - f_.ymin);
    for (int i = 0; i < f_.width_px; ++i) {
      const double x = f_.xmin + (i + 0.5) / f_.width_px * (f_.xmax - f_.xmin);
      c_.set(f_.left_px + i, f_.top_px + j, colour(i, j, x, y));
    }
  }
}

Rgb seriesColour(int i) {
  static constexpr std::array<Rgb, 6> kColours{
      {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}, {86, 180, 233}}};
  return kColours[static_cast<std::size_t>(i) % kColours.size()];
}

Rgb colourMap(double t) {
  static constexpr std::array<Rgb, 5> kStops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  const double u = std::clamp(t, 0.0, 1.0) * 4.0;
  const auto k = static_cast<std::size_t>(std::min(std::floor(u), 3.0));
  const double f = u - static_cast<double>(k);
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {mix(kStops[k].r, kStops[k + 1].r), mix(kStops[k].g, kStops[k + 1].g),
          mix(kStops[k].b, kStops[k + 1].b)};
}

}  // namespace scorpius::agent::plot
