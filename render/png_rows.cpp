#include "render/png_rows.h"

#include <isa-l/igzip_lib.h>
#include <libdeflate.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

namespace scorpius::render::detail {
namespace {

constexpr std::uint64_t kHigh = 0x8080808080808080ULL;
static_assert(std::endian::native == std::endian::little, "dropAlpha assumes RGBA in bytes 0-3");

// Eight byte-wise differences a - b (mod 256) in one 64-bit word, without carries crossing
// bytes: the high bits are set aside, the low seven subtracted, the high bits put back.
std::uint64_t bytewiseDifference(std::uint64_t a, std::uint64_t b) {
  return ((a | kHigh) - (b & ~kHigh)) ^ ((a ^ ~b) & kHigh);
}

// RGBA RGBA (one 64-bit word, little-endian) -> RGB RGB in its low 6 bytes.
std::uint64_t dropAlpha(std::uint64_t twoPixels) {
  return (twoPixels & 0xFFFFFFULL) | ((twoPixels >> 8) & 0xFFFFFF000000ULL);
}

std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// One filtered row: the filter type byte, then RGB, minus the pixel above when `kUp` (on the
// first row `above` is a zero row). Four pixels at a time in 64-bit words (16 bytes in, 12
// out): the compiler does not vectorise a byte loop with this 4-to-3 pattern; a loop over
// 32-bit pixels took 18.4 M instructions per 720p frame, this one 9.9 M.
template <bool kUp>
void filterRow(const std::uint8_t* row, const std::uint8_t* above, int width,
               std::uint8_t filterType, std::uint8_t* out) {
  out[0] = filterType;
  std::uint8_t* dst = out + 1;
  int x = 0;
  for (; x + 4 <= width; x += 4, row += 16, above += kUp ? 16 : 0, dst += 12) {
    std::uint64_t a = load64(row), b = load64(row + 8);
    if constexpr (kUp) {
      a = bytewiseDifference(a, load64(above));
      b = bytewiseDifference(b, load64(above + 8));
    }
    a = dropAlpha(a);
    b = dropAlpha(b);
    const std::uint64_t first = a | (b << 48);
    const auto rest = static_cast<std::uint32_t>(b >> 16);
    std::memcpy(dst, &first, 8);
    std::memcpy(dst + 8, &rest, 4);
  }
  for (; x < width; ++x, row += 4, above += kUp ? 4 : 0, dst += 3) {
    for (int c = 0; c < 3; ++c) dst[c] = static_cast<std::uint8_t>(row[c] - (kUp ? above[c] : 0));
  }
}

}  // namespace

void filterImageRows(const Image& image, bool up, std::vector<std::uint8_t>& filtered) {
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 3U + 1U;
  filtered.resize(rowBytes * static_cast<std::size_t>(image.height));  // same size: no clearing
  const std::vector<std::uint8_t> zeroRow(up ? static_cast<std::size_t>(image.width) * 4U : 0U, 0);
  std::uint8_t* dst = filtered.data();
  for (int y = 0; y < image.height; ++y, dst += rowBytes) {
    const std::uint8_t* row = image.rgba.data() + image.pixelOffset(0, y);
    if (up) {
      const std::uint8_t* above =
          y > 0 ? image.rgba.data() + image.pixelOffset(0, y - 1) : zeroRow.data();
      filterRow<true>(row, above, image.width, 2, dst);  // PNG filter type 2: Up
    } else {
      filterRow<false>(row, row, image.width, 0, dst);  // type 0: None; `above` unused
    }
  }
}

RowDeflater::~RowDeflater() {
  if (compressor_ != nullptr) libdeflate_free_compressor(compressor_);
}

std::span<const std::uint8_t> RowDeflater::deflate(const Image& image, bool up, Deflater deflater,
                                                   int level) {
  filterImageRows(image, up && image.height > 1, filtered_);  // libpng's rule: no Up on 1 row
  if (deflater == Deflater::IsalFastest) {
    const std::span<const std::uint8_t> stream = deflateWithIsal();
    if (!stream.empty()) return stream;
    level = 1;  // ISA-L refused (no room, or an input beyond its 32-bit sizes)
  }
  return deflateWithLibdeflate(level);
}

std::span<const std::uint8_t> RowDeflater::deflateWithLibdeflate(int level) {
  if (compressor_ == nullptr || level != level_) {
    if (compressor_ != nullptr) libdeflate_free_compressor(compressor_);
    compressor_ = libdeflate_alloc_compressor(level);
    level_ = compressor_ != nullptr ? level : -1;
    if (compressor_ == nullptr) return {};
  }
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor_, filtered_.size());
  if (compressed_.size() < bound) compressed_.resize(bound);
  const std::size_t bytes = libdeflate_zlib_compress(compressor_, filtered_.data(),
                                                     filtered_.size(), compressed_.data(), bound);
  last_ = Deflater::Libdeflate;
  return {compressed_.data(), bytes};  // the bound always fits: bytes > 0
}

// One stateless call over the whole buffer, with room for stored blocks (5 bytes per 64 KiB
// block of incompressible input) plus the zlib header and trailer, so it does not overflow.
std::span<const std::uint8_t> RowDeflater::deflateWithIsal() {
  const std::size_t bound = filtered_.size() + filtered_.size() / 1024 + 1024;
  if (bound > std::numeric_limits<std::uint32_t>::max()) return {};
  if (isalHashes_.empty()) isalHashes_.resize(ISAL_DEF_LVL1_DEFAULT);
  if (compressed_.size() < bound) compressed_.resize(bound);
  isal_zstream stream;
  isal_deflate_stateless_init(&stream);
  stream.next_in = filtered_.data();
  stream.avail_in = static_cast<std::uint32_t>(filtered_.size());
  stream.next_out = compressed_.data();
  stream.avail_out = static_cast<std::uint32_t>(bound);
  stream.level = 1;
  stream.level_buf = isalHashes_.data();
  stream.level_buf_size = static_cast<std::uint32_t>(isalHashes_.size());
  stream.gzip_flag = IGZIP_ZLIB;
  stream.end_of_stream = 1;
  if (isal_deflate_stateless(&stream) != COMP_OK) return {};
  last_ = Deflater::IsalFastest;
  return {compressed_.data(), stream.total_out};
}

}  // namespace scorpius::render::detail
