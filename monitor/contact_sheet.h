#pragma once
// A contact sheet: rendered frames laid out in a grid on the CPU, a caption under each tile and
// a title line above, the event's tile framed. Pure image composition: no GL.

#include <string>
#include <string_view>
#include <vector>

#include "monitor/text_raster.h"
#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct SheetGrid {
  int columns = 3;
  int rows = 3;
};

// "COLUMNSxROWS", 1..10 each: "--grid: expected COLUMNSxROWS such as 3x3, got '3'".
Result<SheetGrid> parseGrid(const std::string& text);

// The game times of a sheet's tiles: `count` times `around_s * 2 / (count - 1)` apart, one of
// them the event's own, centred on it as far as the source's first and last frame allow (a
// source too short for every tile gets fewer).
struct TilePlan {
  std::vector<double> times_s;
  std::size_t eventTile = 0;
};
TilePlan planTiles(double event_s, double first_s, double last_s, double around_s, int count);

struct SheetTile {
  render::Image image;  // every tile of a sheet has the same size
  std::string caption;
  bool highlight = false;  // the event's own frame
};

struct SheetGeometry {
  int margin_px = 0;
  int caption_px = 0;  // height of the caption strip under each tile
  int title_px = 0;    // height of the title strip above the grid
  int width = 0;
  int height = 0;
};

// Margins and text heights follow the tile height, so a sheet of 4K tiles stays legible.
SheetGeometry sheetGeometry(const SheetGrid& grid, int tileWidth, int tileHeight);

// Tiles in reading order; fewer tiles than cells leave the last cells blank. Fails when the
// tiles differ in size or the sheet would exceed the largest image side.
Result<render::Image> composeContactSheet(const std::vector<SheetTile>& tiles,
                                          const SheetGrid& grid, std::string_view title,
                                          TextRaster& text);

}  // namespace scorpius::cli
