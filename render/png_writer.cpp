#include "render/png_writer.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <span>
#include <string>

#include <png.h>

#include "render/png_rows.h"

namespace scorpius::render {
namespace {

// zlib's memLevel (hash table and block buffer size), 8 by default. 6 measured 25 % fewer
// instructions per 720p frame at level 3 with a file 0.5 % smaller (smaller tables stay in
// cache, and at level 3 the shorter hash chains lose almost no matches); 9 was slower.
constexpr int kZlibMemLevel = 6;

int filterFlags(PngFilter filter) {
  switch (filter) {
    case PngFilter::None:
      return PNG_FILTER_NONE;
    case PngFilter::Sub:
      return PNG_FILTER_SUB;
    case PngFilter::Up:
      return PNG_FILTER_UP;
    case PngFilter::Average:
      return PNG_FILTER_AVG;
    case PngFilter::Paeth:
      return PNG_FILTER_PAETH;
    case PngFilter::All:
      return PNG_ALL_FILTERS;
  }
  return PNG_FILTER_UP;
}

void appendToVector(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flushNothing(png_structp /*png*/) {}

struct WriteStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  WriteStructs(const WriteStructs&) = delete;
  WriteStructs& operator=(const WriteStructs&) = delete;
  WriteStructs() = default;
  ~WriteStructs() { png_destroy_write_struct(&png, &info); }
};

// An 8-bit RGB file of the image's size written into out. Called after the caller's setjmp:
// libpng may jump out of it back there.
void startRgbFile(const WriteStructs& s, const Image& image, std::vector<std::uint8_t>& out) {
  png_set_write_fn(s.png, &out, appendToVector, flushNothing);
  png_set_IHDR(s.png, s.info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
}

// libpng reports errors by longjmp, so this function holds no objects with destructors between
// setjmp and the calls that may jump.
bool encodeRows(WriteStructs& s, const Image& image, const PngOptions& options, png_bytepp rows,
                std::vector<std::uint8_t>& out) {
  if (setjmp(png_jmpbuf(s.png))) return false;  // NOLINT(cert-err52-cpp): libpng's contract
  startRgbFile(s, image, out);
  png_set_compression_level(s.png, options.level);
  png_set_compression_mem_level(s.png, kZlibMemLevel);
  png_set_filter(s.png, PNG_FILTER_TYPE_BASE, filterFlags(options.filter));
  png_write_info(s.png, s.info);
  png_set_filler(s.png, 0, PNG_FILLER_AFTER);  // input rows are RGBA; the file holds RGB
  png_write_image(s.png, rows);
  png_write_end(s.png, nullptr);
  return true;
}

// None and Up: the zlib stream is made from the image directly (png_rows.h) and libpng writes
// the signature, IHDR, the IDAT chunks around that stream (with their CRCs) and IEND.
constexpr std::size_t kIdatChunk = std::size_t{64} * 1024;

bool writeChunks(WriteStructs& s, const Image& image, std::span<const std::uint8_t> zlibStream,
                 std::vector<std::uint8_t>& out) {
  if (setjmp(png_jmpbuf(s.png))) return false;  // NOLINT(cert-err52-cpp): libpng's contract
  startRgbFile(s, image, out);
  png_write_info(s.png, s.info);
  for (std::size_t at = 0; at < zlibStream.size(); at += kIdatChunk) {
    png_write_chunk(s.png, reinterpret_cast<png_const_bytep>("IDAT"), zlibStream.data() + at,
                    std::min(kIdatChunk, zlibStream.size() - at));
  }
  png_write_chunk(s.png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  return true;
}

// Levels keep zlib's scale. The fast range 1-3 takes ISA-L's igzip level 1: on 720p frames
// 0.57 ms for 57 KiB without overlays and 1.00 ms for 122 KiB with, where libdeflate's fastest
// level took 3.56 ms for 45 KiB and 4.10 ms for 107 KiB (docs/performance.md, session 10). 0
// stores, and 4-9 pass to libdeflate's same level, smaller files for more time.
detail::Deflater deflaterFor(int pngLevel) {
  return pngLevel >= 1 && pngLevel <= 3 ? detail::Deflater::IsalFastest
                                        : detail::Deflater::Libdeflate;
}

bool filteredHere(PngFilter filter) {
  return filter == PngFilter::None || filter == PngFilter::Up;
}

}  // namespace

PngEncoder::PngEncoder() : rows_(std::make_unique<detail::RowDeflater>()) {}
PngEncoder::~PngEncoder() = default;
PngEncoder::PngEncoder(PngEncoder&&) noexcept = default;
PngEncoder& PngEncoder::operator=(PngEncoder&&) noexcept = default;

Result<std::vector<std::uint8_t>> PngEncoder::encode(const Image& image,
                                                     const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4U) {
    return Error{"png: image of " + std::to_string(image.width) + "x" +
                 std::to_string(image.height) + " with " + std::to_string(image.rgba.size()) +
                 " bytes is not a valid RGBA image"};
  }
  if (options.level < 0 || options.level > 9) {
    return Error{"png: compression level " + std::to_string(options.level) + " is not in 0..9"};
  }
  WriteStructs s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (s.png != nullptr) s.info = png_create_info_struct(s.png);
  if (s.png == nullptr || s.info == nullptr) return Error{"png: out of memory creating encoder"};
  std::vector<std::uint8_t> out;
  out.reserve(image.rgba.size() / 16U);
  if (filteredHere(options.filter)) {
    const bool up = options.filter == PngFilter::Up;
    const std::span<const std::uint8_t> zlibStream =
        rows_->deflate(image, up, deflaterFor(options.level), options.level);
    if (zlibStream.empty()) return Error{"png: out of memory compressing the image"};
    if (!writeChunks(s, image, zlibStream, out)) return Error{"png: libpng failed to encode"};
    return out;
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + image.pixelOffset(0, y));  // libpng is not const
  }
  if (!encodeRows(s, image, options, rows.data(), out))
    return Error{"png: libpng failed to encode"};
  return out;
}

Result<std::vector<std::uint8_t>> encodePng(const Image& image, const PngOptions& options) {
  return PngEncoder().encode(image, options);
}

Result<Image> decodePng(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    return Error{path.string() + ": cannot read PNG: " + png.message};
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    return Error{path.string() + ": corrupt PNG: " + message};
  }
  return image;
}

}  // namespace scorpius::render
