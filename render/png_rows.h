#pragma once
// The image data of a PNG written straight from an RGBA Image: each row filtered (None or Up)
// with its alpha dropped in one pass, and the rows deflated by zlib into the zlib stream that
// the IDAT chunks hold. libpng's png_write_image produces the same stream (same zlib settings,
// same bytes) but pays per row for a copy into its row buffer, a separate alpha strip and a
// filter score it computes even when only one filter is allowed: a quarter of a 720p encode
// (docs/rendering.md, Performance). Internal to png_writer.cpp.

#include <cstdint>
#include <vector>

#include "render/image.h"

namespace scorpius::render::detail {

// Appends to `out` the zlib stream (zlib `level` and `memLevel`; window and strategy as
// libpng chooses them) of `image`'s RGB rows, each prefixed by its filter type: Up
// when `up`, else None. Returns false only when zlib fails (out of memory).
bool deflateImageRows(const Image& image, bool up, int level, int memLevel,
                      std::vector<std::uint8_t>& out);

}  // namespace scorpius::render::detail
