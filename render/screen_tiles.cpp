#include "render/screen_tiles.h"

#include <algorithm>
#include <cstring>

namespace scorpius::render {
namespace {

bool sameRect(const PixelRect& a, const PixelRect& b) {
  return a.x0 == b.x0 && a.x1 == b.x1 && a.y0 == b.y0 && a.y1 == b.y1;
}

std::size_t rowBytes(const PixelRect& r) {
  return static_cast<std::size_t>(r.x1 - r.x0) * 4U;
}

// Whether rect's pixels in `image` equal `pixels` (rows one after another).
bool samePixels(const Image& image, const PixelRect& r, const std::vector<std::uint8_t>& pixels) {
  const std::size_t row = rowBytes(r);
  if (pixels.size() != row * static_cast<std::size_t>(r.y1 - r.y0)) return false;
  const std::uint8_t* stored = pixels.data();
  for (int y = r.y0; y < r.y1; ++y, stored += row) {
    if (std::memcmp(image.rgba.data() + image.pixelOffset(r.x0, y), stored, row) != 0) return false;
  }
  return true;
}

void copyOut(const Image& image, const PixelRect& r, std::vector<std::uint8_t>& pixels) {
  const std::size_t row = rowBytes(r);
  pixels.resize(row * static_cast<std::size_t>(r.y1 - r.y0));
  std::uint8_t* out = pixels.data();
  for (int y = r.y0; y < r.y1; ++y, out += row)
    std::memcpy(out, image.rgba.data() + image.pixelOffset(r.x0, y), row);
}

void copyIn(Image& image, const PixelRect& r, const std::vector<std::uint8_t>& pixels) {
  const std::size_t row = rowBytes(r);
  const std::uint8_t* in = pixels.data();
  for (int y = r.y0; y < r.y1; ++y, in += row)
    std::memcpy(image.rgba.data() + image.pixelOffset(r.x0, y), in, row);
}

}  // namespace

void ScreenTileCache::beginFrame(int width, int height) {
  if (width != width_ || height != height_) bands_.clear();
  width_ = width;
  height_ = height;
  tables_.trim();
}

ScreenTileCache::Tile& ScreenTileCache::tileAt(int band, std::size_t slot) {
  if (bands_.size() <= static_cast<std::size_t>(band)) bands_.resize(band + 1);
  std::vector<Tile>& tiles = bands_[band];
  if (tiles.size() <= slot) tiles.resize(slot + 1);
  return tiles[slot];
}

ScreenTileCache::Use ScreenTileCache::restore(int band, std::size_t slot, PixelRect rect, Key& key,
                                              Image& image) {
  Tile& tile = tileAt(band, slot);
  if (tile.valid) {
    if (sameRect(tile.rect, rect) && tile.key == key && samePixels(image, rect, tile.before)) {
      copyIn(image, rect, tile.after);
      ++hits_;
      tile.backoff = 0;
      return Use::Copied;
    }
    // Changed: draw it without storing for a while, longer each time it changes again.
    tile.valid = false;
    tile.backoff = std::min(kMaxBackoff, std::max(1, 2 * tile.backoff));
    tile.skip = tile.backoff - 1;
    ++misses_;
    ++unstored_;
    return Use::Draw;
  }
  ++misses_;
  tile.rect = rect;
  tile.key.swap(key);
  copyOut(image, rect, tile.before);
  return Use::DrawAndStore;
}

bool ScreenTileCache::skipping(int band, std::size_t slot) {
  Tile& tile = tileAt(band, slot);
  if (tile.skip == 0) return false;
  --tile.skip;
  ++misses_;
  ++unstored_;
  return true;
}

void ScreenTileCache::store(int band, std::size_t slot, const Image& image) {
  Tile& tile = tileAt(band, slot);
  copyOut(image, tile.rect, tile.after);
  tile.valid = true;
}

}  // namespace scorpius::render
