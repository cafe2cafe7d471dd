#include "render/png_rows.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>

namespace scorpius::render::detail {
namespace {

constexpr int kRowsPerBatch = 16;  // ~60 KiB of filtered rows at 1280 px: in L2
constexpr std::size_t kOutputStep = std::size_t{64} * 1024;  // output grows in these steps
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

struct Deflater {
  z_stream z{};
  bool open = false;
  ~Deflater() {
    if (open) deflateEnd(&z);
  }
};

// Runs deflate over the input set in `z` until it is consumed (or the stream ends on
// Z_FINISH), growing `out` as needed.
bool pump(z_stream& z, int flush, std::vector<std::uint8_t>& out, std::size_t& used) {
  for (;;) {
    if (out.size() - used < 1024) out.resize(out.size() + kOutputStep);
    z.next_out = out.data() + used;
    z.avail_out = static_cast<uInt>(out.size() - used);
    const int result = deflate(&z, flush);
    used = out.size() - z.avail_out;
    if (result == Z_STREAM_END) return true;
    if (result != Z_OK && result != Z_BUF_ERROR) return false;
    if (flush != Z_FINISH && z.avail_in == 0) return true;
  }
}

// libpng's choice for small images: the smallest window that still holds all the data (plus
// zlib's look-ahead), 512 bytes at least, so a tiny image compresses exactly as libpng does.
int windowBitsFor(std::size_t dataBytes) {
  int bits = 15;
  if (dataBytes <= 16384) {
    while (bits > 9 && dataBytes + 262 <= (std::size_t{1} << (bits - 1))) --bits;
  }
  return bits;
}

}  // namespace

bool deflateImageRows(const Image& image, bool up, int level, int memLevel,
                      std::vector<std::uint8_t>& out) {
  const std::size_t filteredRow = static_cast<std::size_t>(image.width) * 3U + 1U;
  const int windowBits = windowBitsFor(filteredRow * static_cast<std::size_t>(image.height));
  up = up && image.height > 1;  // libpng turns Up off for a single row; do the same
  // libpng's default strategy: Z_FILTERED for filtered rows (it matters from level 4 up).
  const int strategy = up ? Z_FILTERED : Z_DEFAULT_STRATEGY;
  Deflater d;
  if (deflateInit2(&d.z, level, Z_DEFLATED, windowBits, memLevel, strategy) != Z_OK) {
    return false;
  }
  d.open = true;
  std::vector<std::uint8_t> batch(filteredRow * kRowsPerBatch);
  const std::vector<std::uint8_t> zeroRow(static_cast<std::size_t>(image.width) * 4U, 0);
  std::size_t used = out.size();
  const std::uint8_t filterType = up ? 2 : 0;  // PNG filter types: 0 None, 2 Up
  for (int y0 = 0; y0 < image.height; y0 += kRowsPerBatch) {
    const int rows = std::min(kRowsPerBatch, image.height - y0);
    for (int r = 0; r < rows; ++r) {
      const int y = y0 + r;
      const std::uint8_t* row = image.rgba.data() + image.pixelOffset(0, y);
      std::uint8_t* filtered = batch.data() + static_cast<std::size_t>(r) * filteredRow;
      if (up) {
        const std::uint8_t* above =
            y > 0 ? image.rgba.data() + image.pixelOffset(0, y - 1) : zeroRow.data();
        filterRow<true>(row, above, image.width, filterType, filtered);
      } else {
        filterRow<false>(row, row, image.width, filterType, filtered);  // `above` unused
      }
    }
    d.z.next_in = batch.data();
    d.z.avail_in = static_cast<uInt>(filteredRow * static_cast<std::size_t>(rows));
    const bool last = y0 + rows >= image.height;
    if (!pump(d.z, last ? Z_FINISH : Z_NO_FLUSH, out, used)) return false;
  }
  out.resize(used);
  return true;
}

}  // namespace scorpius::render::detail
