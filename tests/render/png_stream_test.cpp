// encodePng's own row path (None and Up, png_rows.h, compressed by libdeflate): the scanlines
// inside its zlib stream (inflated by zlib) must be the ones libpng's png_write_image filters
// with the same filter, byte for byte, and the file must decode (libpng) to the same pixels, on
// real rendered frames (the Nao capture goldens) and on odd sizes. A reused PngEncoder must
// give the bytes of a fresh one, and the level must keep zlib's meaning.

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>
#include <filesystem>

#include "render/png_rows.h"
#include "render/png_writer.h"

namespace scorpius::render {
namespace {

namespace fs = std::filesystem;

// The concatenated payload of every IDAT chunk, whatever the chunking: the zlib stream.
std::vector<std::uint8_t> zlibStream(const std::vector<std::uint8_t>& png) {
  std::vector<std::uint8_t> stream;
  std::size_t at = 8;  // after the signature
  while (at + 12 <= png.size()) {
    const std::uint32_t length = (std::uint32_t{png[at]} << 24) |
                                 (std::uint32_t{png[at + 1]} << 16) |
                                 (std::uint32_t{png[at + 2]} << 8) | png[at + 3];
    if (std::memcmp(&png[at + 4], "IDAT", 4) == 0) {
      stream.insert(stream.end(), png.begin() + static_cast<std::ptrdiff_t>(at + 8),
                    png.begin() + static_cast<std::ptrdiff_t>(at + 8 + length));
    }
    at += 12 + length;
  }
  return stream;
}

// The scanlines (filter byte + filtered row, each row) that the PNG's zlib stream holds,
// inflated by zlib, which checks the stream's header, its Adler-32 and that it ends.
std::vector<std::uint8_t> scanlines(const std::vector<std::uint8_t>& png) {
  std::vector<std::uint8_t> stream = zlibStream(png);
  EXPECT_GE(stream.size(), 2U);
  if (stream.size() < 2) return {};
  EXPECT_EQ(stream[0] & 0x0F, 8);                    // CM = deflate
  EXPECT_EQ((stream[0] * 256 + stream[1]) % 31, 0);  // FCHECK
  std::vector<std::uint8_t> out(std::size_t{1} << 16);
  z_stream z{};
  EXPECT_EQ(inflateInit(&z), Z_OK);
  z.next_in = stream.data();
  z.avail_in = static_cast<uInt>(stream.size());
  int result = Z_OK;
  while (result == Z_OK) {
    if (z.total_out == out.size()) out.resize(out.size() * 2);
    z.next_out = out.data() + z.total_out;
    z.avail_out = static_cast<uInt>(out.size() - z.total_out);
    result = inflate(&z, Z_NO_FLUSH);
  }
  EXPECT_EQ(result, Z_STREAM_END);
  EXPECT_EQ(z.avail_in, 0U);  // nothing after the stream's end
  out.resize(z.total_out);
  inflateEnd(&z);
  return out;
}

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

// The reference: libpng's own row API, one filter, the alpha stripped by png_set_filler, the
// zlib settings encodePng documents (level, memLevel 6).
bool libpngRows(png_structp png, png_infop info, const Image& image, int level, int filter,
                png_bytepp rows, std::vector<std::uint8_t>& out) {
  if (setjmp(png_jmpbuf(png))) return false;  // NOLINT(cert-err52-cpp): libpng's contract
  png_set_write_fn(png, &out, appendBytes, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  png_set_compression_mem_level(png, 6);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filter);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

std::vector<std::uint8_t> referencePng(const Image& image, int level, int filter) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  rows.reserve(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows.push_back(const_cast<png_bytep>(image.rgba.data() + image.pixelOffset(0, y)));
  }
  std::vector<std::uint8_t> out;
  const bool ok = libpngRows(png, info, image, level, filter, rows.data(), out);
  png_destroy_write_struct(&png, &info);
  EXPECT_TRUE(ok);
  return out;
}

Image pattern(int w, int h) {
  Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4U)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    image.rgba[i] = static_cast<std::uint8_t>((i * 2654435761U) >> 13);  // all byte values
  }
  return image;
}

fs::path tmpFile(const std::string& name) {
  const fs::path dir = fs::path(SCORPIUS_BINARY_DIR) / "render-test-tmp" / "png-stream";
  fs::create_directories(dir);
  return dir / name;
}

void expectSameRgb(const Image& decoded, const Image& source) {
  ASSERT_EQ(decoded.width, source.width);
  ASSERT_EQ(decoded.height, source.height);
  std::size_t different = 0;
  for (std::size_t i = 0; i < source.rgba.size(); ++i) {
    if (i % 4 != 3 && decoded.rgba[i] != source.rgba[i]) ++different;
  }
  EXPECT_EQ(different, 0U);
}

TEST(PngStream, RealFramesHoldLibpngsScanlinesAndTheSamePixels) {
  const fs::path goldens = fs::path(SCORPIUS_SOURCE_DIR) / "tests" / "golden" / "render";
  for (const char* name :
       {"nao_msg299_broadcast.png", "nao_msg120_top.png", "spheres_kickoff_goal-left.png"}) {
    SCOPED_TRACE(name);
    auto frame = decodePng(goldens / name);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    for (const auto& [filter, libpngFilter] :
         {std::pair{PngFilter::Up, PNG_FILTER_UP}, std::pair{PngFilter::None, PNG_FILTER_NONE}}) {
      auto png = encodePng(*frame, PngOptions{3, filter});
      ASSERT_TRUE(png.ok()) << png.error().message;
      EXPECT_EQ(scanlines(*png), scanlines(referencePng(*frame, 3, libpngFilter)));
      ASSERT_TRUE(writeFileAtomically(tmpFile("frame.png"), *png, false).ok());
      auto decoded = decodePng(tmpFile("frame.png"));
      ASSERT_TRUE(decoded.ok()) << decoded.error().message;
      expectSameRgb(*decoded, *frame);
    }
  }
}

// Widths around the 4-pixel step of the row packer (and 1, where libpng also drops Sub-like
// filters), a single row (libpng turns Up off there), every byte value.
TEST(PngStream, OddSizesMatchLibpngAndRoundTrip) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{1, 5}, std::pair{2, 3}, std::pair{3, 1},
                             std::pair{5, 4}, std::pair{7, 9}, std::pair{67, 31}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const Image image = pattern(w, h);
    for (const int level : {0, 3, 9}) {
      SCOPED_TRACE("level " + std::to_string(level));
      auto none = encodePng(image, PngOptions{level, PngFilter::None});
      ASSERT_TRUE(none.ok()) << none.error().message;
      EXPECT_EQ(scanlines(*none), scanlines(referencePng(image, level, PNG_FILTER_NONE)));
      auto png = encodePng(image, PngOptions{level, PngFilter::Up});
      ASSERT_TRUE(png.ok()) << png.error().message;
      EXPECT_EQ(scanlines(*png), scanlines(referencePng(image, level, PNG_FILTER_UP)));
      ASSERT_TRUE(writeFileAtomically(tmpFile("odd.png"), *png, false).ok());
      auto decoded = decodePng(tmpFile("odd.png"));
      ASSERT_TRUE(decoded.ok()) << decoded.error().message;
      expectSameRgb(*decoded, image);
    }
  }
}

// FrameSink's workers keep one encoder for a whole stream: after other sizes, filters and
// levels it must still write exactly what a fresh encoder writes.
TEST(PngStream, AReusedEncoderWritesWhatAFreshOneWrites) {
  const fs::path goldens = fs::path(SCORPIUS_SOURCE_DIR) / "tests" / "golden" / "render";
  auto frame = decodePng(goldens / "nao_msg299_broadcast.png");
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  PngEncoder encoder;
  for (const auto& [image, options] :
       {std::pair{&*frame, PngOptions{}}, std::pair{&*frame, PngOptions{6, PngFilter::Up}},
        std::pair{&*frame, PngOptions{}}}) {
    const Image small = pattern(7, 9);
    ASSERT_TRUE(encoder.encode(small, PngOptions{9, PngFilter::Up}).ok());
    auto reused = encoder.encode(*image, options);
    auto fresh = encodePng(*image, options);
    ASSERT_TRUE(reused.ok() && fresh.ok());
    EXPECT_EQ(*reused, *fresh);
  }
}

// The level keeps zlib's meaning on a real frame: 0 stores (the stream is longer than the
// scanlines it holds), 9 is no larger than the default 3, and 1-3 are one setting.
TEST(PngStream, LevelsKeepZlibsMeaning) {
  const fs::path goldens = fs::path(SCORPIUS_SOURCE_DIR) / "tests" / "golden" / "render";
  auto frame = decodePng(goldens / "nao_msg299_broadcast.png");
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const std::size_t rawBytes = static_cast<std::size_t>(frame->width * 3 + 1) * frame->height;
  auto stored = encodePng(*frame, PngOptions{0, PngFilter::None});
  auto fast = encodePng(*frame, PngOptions{1, PngFilter::None});
  auto fallback = encodePng(*frame, PngOptions{3, PngFilter::None});
  auto best = encodePng(*frame, PngOptions{9, PngFilter::None});
  ASSERT_TRUE(stored.ok() && fast.ok() && fallback.ok() && best.ok());
  EXPECT_GT(zlibStream(*stored).size(), rawBytes);
  EXPECT_EQ(*fast, *fallback);
  EXPECT_LE(best->size(), fallback->size());
  EXPECT_LT(fallback->size(), rawBytes / 4);  // a rendered frame is mostly flat colour
}

// The fast levels are ISA-L's stream, not a silent fall-back to libdeflate, on a real frame
// and on noise (all byte values, which deflate cannot shrink); each stream inflates, through
// zlib's checks, to exactly the scanlines it was given.
TEST(PngStream, TheFastLevelsAreIsalsAndInflateToTheirScanlines) {
  const fs::path goldens = fs::path(SCORPIUS_SOURCE_DIR) / "tests" / "golden" / "render";
  auto frame = decodePng(goldens / "nao_msg299_broadcast.png");
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  for (const Image& image : {*frame, pattern(331, 97)}) {
    for (const bool up : {false, true}) {
      detail::RowDeflater deflater;
      const std::span<const std::uint8_t> stream =
          deflater.deflate(image, up, detail::Deflater::IsalFastest, 3);
      EXPECT_EQ(deflater.lastDeflater(), detail::Deflater::IsalFastest);
      std::vector<std::uint8_t> expected;
      detail::filterImageRows(image, up, expected);
      std::vector<std::uint8_t> inflated(expected.size() + 1);
      uLongf size = inflated.size();
      ASSERT_EQ(uncompress(inflated.data(), &size, stream.data(), stream.size()), Z_OK);
      inflated.resize(size);
      EXPECT_TRUE(inflated == expected) << image.width << "x" << image.height << " up " << up;
    }
  }
  // Through the encoder, level 3 (the default) writes ISA-L's stream, and the file decodes to
  // the frame's pixels.
  auto png = encodePng(*frame, PngOptions{3, PngFilter::None});
  ASSERT_TRUE(png.ok());
  const fs::path file = tmpFile("isal.png");
  ASSERT_TRUE(writeFileAtomically(file, *png).ok());
  auto decoded = decodePng(file);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  expectSameRgb(*decoded, *frame);
}

}  // namespace
}  // namespace scorpius::render
