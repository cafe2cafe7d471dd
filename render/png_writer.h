#pragma once
// PNG encoding and decoding (libpng) and the atomic file write every output goes through.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::render {

enum class PngFilter : std::uint8_t { None, Sub, Up, Average, Paeth, All };

// Defaults: the fastest choice measured for streaming 720p frames (docs/performance.md,
// sessions 5 and 10): level 3 + None, which ISA-L's igzip compresses in 0.57 ms to 57 KiB for
// a plain frame and in 1.00 ms to 122 KiB with all overlays. Goldens use level 9 + None. None
// and Up are filtered by the encoder itself straight from the RGBA rows into one buffer, which
// is compressed whole (png_rows.h); `level` keeps zlib's meaning (0 stores, 1 fastest .. 9
// smallest): 1-3 select ISA-L's level 1, 4-9 libdeflate's same level (png_writer.cpp). Sub,
// Average, Paeth and All go through libpng and zlib (memLevel 6) at that zlib level.
struct PngOptions {
  int level = 3;  // 0..9
  PngFilter filter = PngFilter::None;
};

namespace detail {
class RowDeflater;
}

// Encodes the RGB channels of images (alpha is dropped: frames are opaque), keeping the
// compressor and the row buffers from one image to the next: a frame stream (FrameSink's
// workers) holds one per thread. Not thread-safe.
class PngEncoder {
 public:
  PngEncoder();
  ~PngEncoder();
  PngEncoder(PngEncoder&&) noexcept;
  PngEncoder& operator=(PngEncoder&&) noexcept;
  Result<std::vector<std::uint8_t>> encode(const Image& image, const PngOptions& options = {});

 private:
  std::unique_ptr<detail::RowDeflater> rows_;
};

// One image, with a fresh PngEncoder.
Result<std::vector<std::uint8_t>> encodePng(const Image& image, const PngOptions& options = {});

// Decodes any PNG into RGBA, rows top to bottom.
Result<Image> decodePng(const std::filesystem::path& path);

// Writes `bytes` to `path` under a temporary name in the same folder, fsyncs and renames it, so
// a reader never sees a partial file. On any error the temporary is removed and the message
// names the file and the cause (e.g. "No space left on device").
Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes, bool fsyncFile = true);

}  // namespace scorpius::render
