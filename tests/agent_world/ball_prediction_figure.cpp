// Reproduces the paper's Fig. 1 (the mechanical ball prediction against the real ball from the
// monitor) from the real rcssserver3d 0.7.3 run in the monitor fixture, as a PNG:
//   left:  height z over time, messages 166-179 (trainer launch (vel 3 1 1), flight, bounces);
//   right: the rolling ball seen from above, messages 192-249 (until the dropBall at 250).
// Blue line: ball model from the state at the start; red dots: the monitor's positions; grey
// ticks every 0.1 m / 0.1 s. Usage: ball_prediction_figure OUT.png

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "soccer/ball_model.h"
#include "tests/agent_world/fixture_ball_track.h"

namespace {

using scorpius::BallSample;
constexpr int kW = 1200, kH = 500, kPad = 40;

struct Canvas {
  std::vector<unsigned char> rgb = std::vector<unsigned char>(kW * kH * 3, 255);
  void dot(int x, int y, int r, unsigned char cr, unsigned char cg, unsigned char cb) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (dx * dx + dy * dy > r * r || x + dx < 0 || y + dy < 0 || x + dx >= kW || y + dy >= kH)
          continue;
        unsigned char* p = &rgb[static_cast<std::size_t>(((y + dy) * kW + x + dx) * 3)];
        p[0] = cr, p[1] = cg, p[2] = cb;
      }
  }
  void line(double x0, double y0, double x1, double y1, int r, unsigned char c0, unsigned char c1,
            unsigned char c2) {
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      dot(static_cast<int>(x0 + (x1 - x0) * i / n), static_cast<int>(y0 + (y1 - y0) * i / n), r, c0,
          c1, c2);
    }
  }
};

// A panel maps data (u, v) into a pixel box with equal or free scales.
struct Panel {
  int left, top, width, height;
  double u0, u1, v0, v1;
  [[nodiscard]] double px(double u) const { return left + (u - u0) / (u1 - u0) * width; }
  [[nodiscard]] double py(double v) const { return top + height - (v - v0) / (v1 - v0) * height; }
  void frame(Canvas& c, double tick) const {
    for (double u = std::ceil(u0 / tick) * tick; u <= u1; u += tick)
      c.line(px(u), top + height, px(u), top + height - 6, 0, 120, 120, 120);
    for (double v = std::ceil(v0 / tick) * tick; v <= v1; v += tick)
      c.line(left, py(v), left + 6, py(v), 0, 120, 120, 120);
    c.line(left, top, left, top + height, 0, 0, 0, 0);
    c.line(left, top + height, left + width, top + height, 0, 0, 0, 0);
  }
};

bool writePng(const char* path, const Canvas& c) {
  FILE* f = std::fopen(path, "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, kW, kH, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < kH; ++y) png_write_row(png, &c.rgb[static_cast<std::size_t>(y * kW * 3)]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ball_prediction_figure OUT.png\n");
    return 2;
  }
  auto track = scorpius::readFixtureBallTrack("rcssserver3d-monitor-sample.txt");
  if (!track) {
    std::fprintf(stderr, "%s\n", track.error().message.c_str());
    return 1;
  }
  const scorpius::ball::BallModelParams p;
  Canvas c;
  const auto flight = scorpius::samplesBetween(*track, 166, 179);
  const auto roll = scorpius::samplesBetween(*track, 192, 249);
  const double t0 = flight[1].time_s;
  const Panel a{kPad, kPad, kW / 2 - 2 * kPad, kH - 2 * kPad, 0.0, flight.back().time_s - t0 + 0.05,
                0.0,  0.6};
  a.frame(c, 0.1);
  const scorpius::BallState sa = scorpius::stateAt(flight, 1);
  for (double t = 0; t < a.u1; t += 0.005) {
    const auto s0 = scorpius::ball::predict(sa, t, p),
               s1 = scorpius::ball::predict(sa, t + 0.005, p);
    c.line(a.px(t), a.py(s0.pos_m.z()), a.px(t + 0.005), a.py(s1.pos_m.z()), 1, 30, 80, 220);
  }
  for (std::size_t i = 1; i < flight.size(); ++i)
    c.dot(static_cast<int>(a.px(flight[i].time_s - t0)),
          static_cast<int>(a.py(flight[i].pos_m.z())), 4, 220, 30, 30);
  // Right: x-y of the roll, equal scales.
  const auto sb = scorpius::stateAt(roll, 2);
  const Eigen::Vector2d stop = scorpius::ball::stopPoint(sb, p);
  double xmin = std::min(stop.x(), roll.back().pos_m.x()) - 0.1, xmax = roll[2].pos_m.x() + 0.1;
  double ymid = 0.5 * (roll[2].pos_m.y() + stop.y());
  const double span = xmax - xmin;
  const int bw = kW / 2 - 2 * kPad, bh = kH - 2 * kPad;
  const Panel b{kW / 2 + kPad,
                kPad,
                bw,
                bh,
                xmin,
                xmax,
                ymid - span * bh / bw / 2,
                ymid + span * bh / bw / 2};
  b.frame(c, 0.1);
  for (double t = 0; t < 6.0; t += 0.01) {
    const auto s0 = scorpius::ball::predict(sb, t, p),
               s1 = scorpius::ball::predict(sb, t + 0.01, p);
    c.line(b.px(s0.pos_m.x()), b.py(s0.pos_m.y()), b.px(s1.pos_m.x()), b.py(s1.pos_m.y()), 1, 30,
           80, 220);
  }
  for (std::size_t i = 2; i < roll.size(); ++i)
    c.dot(static_cast<int>(b.px(roll[i].pos_m.x())), static_cast<int>(b.py(roll[i].pos_m.y())), 3,
          220, 30, 30);
  if (!writePng(argv[1], c)) {
    std::fprintf(stderr, "%s: cannot write the PNG\n", argv[1]);
    return 1;
  }
  std::printf(
      "flight from t=%.2f s (%zu samples), roll from t=%.2f s (%zu samples), predicted rest (%.3f, "
      "%.3f), dropBall at (1.3950, 0.7973)\n",
      t0, flight.size() - 1, roll[2].time_s, roll.size() - 2, stop.x(), stop.y());
  return 0;
}
