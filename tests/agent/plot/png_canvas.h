#pragma once
// PngCanvas: an RGB pixel buffer with thick anti-aliasing-free lines, filled rectangles,
// FreeType text, and an atomic PNG writer (libpng). Just enough to draw the fuzzy figures.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "soccer/result.h"

namespace scorpius::agent::plot {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class PngCanvas {
 public:
  // `fontPath`: a TrueType font for text (empty or missing: text is skipped).
  PngCanvas(int width_px, int height_px, Rgb background, const std::string& fontPath);
  ~PngCanvas();
  PngCanvas(const PngCanvas&) = delete;
  PngCanvas& operator=(const PngCanvas&) = delete;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] Rgb at(int x, int y) const;

  void set(int x, int y, Rgb c);
  void fillRect(int x0, int y0, int x1, int y1, Rgb c);  // inclusive corners
  void line(double x0, double y0, double x1, double y1, Rgb c, int width_px = 1);
  // Text with its baseline-left corner at (x, y); returns the advance in pixels.
  int text(int x, int y, const std::string& s, int size_px, Rgb c);
  int textWidth(const std::string& s, int size_px);

  // Writes to path + ".tmp" and renames, so a failed write never leaves a partial file.
  [[nodiscard]] Status writePng(const std::string& path) const;

 private:
  struct Font;
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
  std::unique_ptr<Font> font_;
};

}  // namespace scorpius::agent::plot
