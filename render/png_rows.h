#pragma once
// The image data of a PNG written straight from an RGBA Image: each row filtered (None or Up)
// with its alpha dropped in one pass into one buffer, and that buffer compressed whole into the
// zlib stream that the IDAT chunks hold. libpng's row API pays per row for a copy into its row
// buffer, a separate alpha strip and a filter score it computes even when only one filter is
// allowed. Two compressors: ISA-L's igzip at its level 1 (libisal-dev), four to six times
// faster than libdeflate's fastest level on rendered frames for files 13-27 % larger, for
// zlib's fast range; libdeflate for the smaller files of the higher levels (docs/performance.md,
// session 10). Internal to png_writer.cpp.

#include <cstdint>
#include <span>
#include <vector>

#include "render/image.h"

struct libdeflate_compressor;

namespace scorpius::render::detail {

// Appends to `filtered` the PNG scanlines of `image`'s RGB: per row its filter type byte and
// the row, minus the row above when `up` (PNG filter Up; the first row's "above" is zero).
void filterImageRows(const Image& image, bool up, std::vector<std::uint8_t>& filtered);

// Which compressor writes the stream.
enum class Deflater : std::uint8_t {
  IsalFastest,  // ISA-L igzip level 1; libdeflate's level 1 if ISA-L cannot (it never did)
  Libdeflate,   // libdeflate at the given level
};

// Keeps the compressors' state (libdeflate's match-finder tables, ISA-L's hash buffer) and the
// filtered and compressed buffers from one frame to the next, so a stream of frames does not
// allocate and fault them in again. Not thread-safe: one per encoder thread.
class RowDeflater {
 public:
  RowDeflater() = default;
  ~RowDeflater();
  RowDeflater(const RowDeflater&) = delete;
  RowDeflater& operator=(const RowDeflater&) = delete;

  // The zlib stream of `image`'s filtered rows, valid until the next call: by ISA-L, or by
  // libdeflate at `level` (0..12; 0 stores). Empty only when a compressor cannot be allocated
  // (out of memory).
  std::span<const std::uint8_t> deflate(const Image& image, bool up, Deflater deflater, int level);
  // Which compressor wrote the last stream (tests: ISA-L's path must not silently fall back).
  [[nodiscard]] Deflater lastDeflater() const { return last_; }

 private:
  std::span<const std::uint8_t> deflateWithLibdeflate(int level);
  std::span<const std::uint8_t> deflateWithIsal();

  libdeflate_compressor* compressor_ = nullptr;
  int level_ = -1;
  std::vector<std::uint8_t> isalHashes_;  // ISA-L's level buffer
  std::vector<std::uint8_t> filtered_, compressed_;
  Deflater last_ = Deflater::Libdeflate;
};

}  // namespace scorpius::render::detail
