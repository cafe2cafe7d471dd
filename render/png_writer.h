#pragma once
// PNG encoding and decoding (libpng) and the atomic file write every output goes through.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::render {

enum class PngFilter : std::uint8_t { None, Sub, Up, Average, Paeth, All };

// Defaults are the streaming choice of rendering-stack.md 2.3: level 3 + UP is 6.5 ms / 86 KB at
// 720p, where libpng's own defaults (level 6, adaptive) take 22 ms. Goldens use level 9 + NONE.
// None and Up are filtered by encodePng itself straight from the RGBA rows (png_rows.h: the
// same zlib stream as libpng's row API, a quarter fewer instructions); zlib runs with
// memLevel 6 for every filter (png_writer.cpp). Sub, Average, Paeth and All go through libpng.
struct PngOptions {
  int level = 3;  // zlib level 0..9
  PngFilter filter = PngFilter::Up;
};

// Encodes the RGB channels of `image` (alpha is dropped: frames are opaque).
Result<std::vector<std::uint8_t>> encodePng(const Image& image, const PngOptions& options = {});

// Decodes any PNG into RGBA, rows top to bottom.
Result<Image> decodePng(const std::filesystem::path& path);

// Writes `bytes` to `path` under a temporary name in the same folder, fsyncs and renames it, so
// a reader never sees a partial file. On any error the temporary is removed and the message
// names the file and the cause (e.g. "No space left on device").
Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes, bool fsyncFile = true);

}  // namespace scorpius::render
