#pragma once
// The image data of a PNG written straight from an RGBA Image: each row filtered (None or Up)
// with its alpha dropped in one pass into one buffer, and that buffer compressed whole by
// libdeflate into the zlib stream that the IDAT chunks hold. libpng's row API pays per row for
// a copy into its row buffer, a separate alpha strip and a filter score it computes even when
// only one filter is allowed; libdeflate's fastest level is faster and smaller on rendered
// frames than zlib's fast levels (docs/rendering.md, "Overlays: where the cost really is").
// Internal to png_writer.cpp.

#include <cstdint>
#include <span>
#include <vector>

#include "render/image.h"

struct libdeflate_compressor;

namespace scorpius::render::detail {

// Appends to `filtered` the PNG scanlines of `image`'s RGB: per row its filter type byte and
// the row, minus the row above when `up` (PNG filter Up; the first row's "above" is zero).
void filterImageRows(const Image& image, bool up, std::vector<std::uint8_t>& filtered);

// Keeps a libdeflate compressor (its match-finder tables) and the filtered and compressed buffers
// from one frame to the next, so a stream of frames does not allocate and fault them in again.
// Not thread-safe: one per encoder thread.
class RowDeflater {
 public:
  RowDeflater() = default;
  ~RowDeflater();
  RowDeflater(const RowDeflater&) = delete;
  RowDeflater& operator=(const RowDeflater&) = delete;

  // The zlib stream of `image`'s filtered rows at libdeflate `level` (0..12; 0 stores), valid
  // until the next call. Empty only when the compressor cannot be allocated (out of memory).
  std::span<const std::uint8_t> deflate(const Image& image, bool up, int level);

 private:
  libdeflate_compressor* compressor_ = nullptr;
  int level_ = -1;
  std::vector<std::uint8_t> filtered_, compressed_;
};

}  // namespace scorpius::render::detail
