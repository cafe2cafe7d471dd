#pragma once
// Tiles of the CPU screen compositor's output kept from one frame to the next.
//
// Why: most screen overlays are the same from frame to frame (the legend, the strategy
// panels while the memberships hold, the labels of players who stand still), and so is the
// frame under them while the camera holds still, yet blending them again cost about 0.4 ms
// of a 720p frame. A tile is a band of 16 rows (the read-back band) times the columns one
// cluster of primitives touches; it keeps the primitives' vertices (the key), the pixels
// under it before drawing and after. When both the key and the pixels under the tile are
// the same as in the last frame, the stored result is copied: the bytes drawing would give,
// since the blend is a function of exactly those inputs. Anything else draws, then stores.
// A tile that changed is drawn without being stored for the next 1, 2, 4 .. 16 frames (a
// label following a player changes every frame, and storing it would only add two copies of
// its pixels), then tried again.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "render/image.h"
#include "render/screen_blend.h"

namespace scorpius::render {

// Columns [x0, x1) and rows [y0, y1) of an image.
struct PixelRect {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

class ScreenTileCache {
 public:
  // One tile's key: the bytes of its primitives (atlas identity and vertices, in order), built
  // by the compositor for each frame.
  using Key = std::vector<std::uint8_t>;

  // Starts a frame of `width` x `height`: tiles of another size are forgotten.
  void beginFrame(int width, int height);

  enum class Use {
    Copied,        // the stored result is in the image
    DrawAndStore,  // draw the tile, then call store()
    Draw,          // draw the tile; it is not stored this frame
  };
  // Tile `slot` of `band`: when its key and the pixels in `rect` equal the stored ones, copies
  // the stored result into `image` (Copied). To be stored, it remembers `key` (swapped out)
  // and the pixels under `rect` (DrawAndStore).
  // Call skipping() first: while a changed tile backs off, it is drawn (Draw) without a key.
  Use restore(int band, std::size_t slot, PixelRect rect, Key& key, Image& image);
  // Whether tile `slot` of `band` is backing off this frame (then draw it, without a key).
  bool skipping(int band, std::size_t slot);
  void store(int band, std::size_t slot, const Image& image);

  // The blend tables of every frame drawn with this cache.
  blend::Tables& tables() { return tables_; }

  // The compositor's working lists for one band, kept here so a frame allocates nothing
  // (a fresh compositor per frame paid page faults for them): primitives by first column,
  // the clusters' columns, each cluster's primitives, and a key.
  struct Scratch {
    std::vector<std::uint32_t> byColumn;
    std::vector<std::pair<int, int>> clusters;
    std::vector<std::vector<std::uint32_t>> members;
    Key key;
  };
  Scratch& scratch() { return scratch_; }

  // Tiles copied and drawn since the cache was made (for the benchmark's report).
  [[nodiscard]] std::uint64_t hits() const { return hits_; }
  [[nodiscard]] std::uint64_t misses() const { return misses_; }
  // Of the misses, tiles drawn without storing them (backing off after a change).
  [[nodiscard]] std::uint64_t unstored() const { return unstored_; }

 private:
  struct Tile {
    PixelRect rect;
    Key key;
    std::vector<std::uint8_t> before, after;  // rect's pixels, rows one after another
    bool valid = false;
    int skip = 0;     // frames left to draw without storing
    int backoff = 0;  // the last skip, doubled after each change up to kMaxBackoff
  };
  static constexpr int kMaxBackoff = 16;
  Tile& tileAt(int band, std::size_t slot);

  int width_ = 0, height_ = 0;
  std::vector<std::vector<Tile>> bands_;
  blend::Tables tables_;
  Scratch scratch_;
  std::uint64_t hits_ = 0, misses_ = 0, unstored_ = 0;
};

}  // namespace scorpius::render
