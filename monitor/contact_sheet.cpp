#include "monitor/contact_sheet.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "render/renderer.h"

namespace scorpius::cli {
namespace {

constexpr int kMaxGridSide = 10;
constexpr Rgb8 kBackground{28, 28, 30};
constexpr Rgb8 kCaption{220, 220, 220};
constexpr Rgb8 kHighlight{255, 176, 32};

void fill(render::Image& image, int x0, int y0, int w, int h, Rgb8 c) {
  for (int y = std::max(0, y0); y < std::min(image.height, y0 + h); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x0 + w); ++x) {
      std::uint8_t* p = &image.rgba[image.pixelOffset(x, y)];
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 255;
    }
  }
}

void blit(render::Image& sheet, const render::Image& tile, int x0, int y0) {
  const auto rowBytes = static_cast<std::size_t>(tile.width) * 4U;
  for (int y = 0; y < tile.height; ++y) {
    std::memcpy(&sheet.rgba[sheet.pixelOffset(x0, y0 + y)], &tile.rgba[tile.pixelOffset(0, y)],
                rowBytes);
  }
}

}  // namespace

Result<SheetGrid> parseGrid(const std::string& text) {
  const auto x = text.find('x');
  SheetGrid g;
  const char* end = text.data() + text.size();
  const bool ok = x != std::string::npos &&
                  std::from_chars(text.data(), text.data() + x, g.columns).ptr == text.data() + x &&
                  std::from_chars(text.data() + x + 1, end, g.rows).ptr == end;
  if (!ok) return Error{"--grid: expected COLUMNSxROWS such as 3x3, got '" + text + "'"};
  if (g.columns < 1 || g.rows < 1 || g.columns > kMaxGridSide || g.rows > kMaxGridSide) {
    return Error{"--grid: " + text + " is out of range (1.." + std::to_string(kMaxGridSide) +
                 " tiles per side)"};
  }
  return g;
}

TilePlan planTiles(double event_s, double first_s, double last_s, double around_s, int count) {
  TilePlan plan;
  if (count <= 1 || around_s <= 0.0) {
    plan.times_s = {event_s};
    return plan;
  }
  const double step = 2.0 * around_s / (count - 1);
  constexpr double kSlack = 1e-6;  // so that a tile exactly on the first or last frame counts
  const int roomBefore = static_cast<int>(std::floor((event_s - first_s) / step + kSlack));
  const int roomAfter = static_cast<int>(std::floor((last_s - event_s) / step + kSlack));
  int before = std::min((count - 1) / 2, std::max(0, roomBefore));
  const int after = std::min(count - 1 - before, std::max(0, roomAfter));
  before = std::min(count - 1 - after, std::max(0, roomBefore));
  for (int i = -before; i <= after; ++i) plan.times_s.push_back(event_s + i * step);
  plan.eventTile = static_cast<std::size_t>(before);
  return plan;
}

SheetGeometry sheetGeometry(const SheetGrid& grid, int tileWidth, int tileHeight) {
  SheetGeometry s;
  s.margin_px = std::max(4, tileHeight / 45);
  s.caption_px = std::max(16, tileHeight / 12);
  s.title_px = s.caption_px * 3 / 2;
  s.width = grid.columns * tileWidth + (grid.columns + 1) * s.margin_px;
  s.height = s.title_px + grid.rows * (tileHeight + s.caption_px) + (grid.rows + 1) * s.margin_px;
  return s;
}

Result<render::Image> composeContactSheet(const std::vector<SheetTile>& tiles,
                                          const SheetGrid& grid, std::string_view title,
                                          TextRaster& text) {
  if (tiles.empty()) return Error{"contact sheet: no frame to lay out"};
  const int tw = tiles.front().image.width;
  const int th = tiles.front().image.height;
  for (const SheetTile& t : tiles) {
    if (t.image.width != tw || t.image.height != th) {
      return Error{"contact sheet: tiles differ in size"};
    }
  }
  const SheetGeometry g = sheetGeometry(grid, tw, th);
  if (g.width > render::kMaxImageSize_px || g.height > render::kMaxImageSize_px) {
    return Error{"contact sheet: " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                 " is larger than " + std::to_string(render::kMaxImageSize_px) +
                 " pixels per side; use a smaller --size or --grid"};
  }
  render::Image sheet{g.width, g.height, {}};
  sheet.rgba.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) * 4U);
  fill(sheet, 0, 0, g.width, g.height, kBackground);
  const int titleSize = g.title_px * 3 / 5;
  text.draw(sheet, title, g.margin_px, g.title_px - g.title_px / 4, titleSize, kCaption);
  const int captionSize = g.caption_px * 3 / 5;
  const std::size_t cells = static_cast<std::size_t>(grid.columns * grid.rows);
  for (std::size_t i = 0; i < tiles.size() && i < cells; ++i) {
    const int col = static_cast<int>(i) % grid.columns;
    const int row = static_cast<int>(i) / grid.columns;
    const int x = g.margin_px + col * (tw + g.margin_px);
    const int y = g.title_px + g.margin_px + row * (th + g.caption_px + g.margin_px);
    const SheetTile& t = tiles[i];
    if (t.highlight) {
      const int b = std::max(2, g.margin_px / 2);
      fill(sheet, x - b, y - b, tw + 2 * b, th + g.caption_px + 2 * b, kHighlight);
      fill(sheet, x, y + th, tw, g.caption_px, kBackground);
    }
    blit(sheet, t.image, x, y);
    const Rgb8 colour = t.highlight ? kHighlight : kCaption;
    text.draw(sheet, t.caption, x + g.margin_px / 2, y + th + g.caption_px - g.caption_px / 3,
              captionSize, colour);
  }
  return sheet;
}

}  // namespace scorpius::cli
