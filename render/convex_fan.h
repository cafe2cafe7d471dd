#pragma once
// Runs of triangles that fan out from one vertex (a disc's fill, a cone, each ribbon quad of a
// ground line: VertexBatch writes fans and quads so) drawn by the CPU compositor as one convex
// polygon. Why: a ground-overlay frame of a match has some 2 000 such triangles, and each one
// set up its three edges and stepped them over every row it spans, where the polygon sets up
// each outer edge once and steps only the edges that span a row. The pixels are the same:
// the fan's triangles partition the polygon, the top-left rule gives a centre on a shared
// edge to exactly one of them, and on an outer edge the triangle and the polygon use the same
// edge; a fan is only merged when that argument holds for its snapped vertices.

#include <cstddef>
#include <span>
#include <vector>

#include "render/image.h"
#include "render/raster_edges.h"
#include "render/span_blend.h"
#include "render/vertex_batch.h"

namespace scorpius::render {

// The most points a merged polygon has (a 48-segment disc has 48).
inline constexpr std::size_t kMaxFanPoints = 64;

// How many triangles from `v` (of `available`, at least 1) continue one fan: the same colour
// and hub (first vertex), each starting where the one before ended.
[[nodiscard]] std::size_t fanLength(const UnlitVertex* v, std::size_t available);

// Appends to `points` the snapped polygon that the fan of `triangles` triangles from `v`
// covers, in the order that puts its interior on each edge's positive side (raster::Edge).
// False, appending nothing, unless it covers exactly its triangles' pixel centres: every
// triangle non-degenerate and turning the same way, the polygon convex, going round once,
// with at most kMaxFanPoints points small enough for exact edge products.
bool appendFanPolygon(const UnlitVertex* v, std::size_t triangles,
                      std::vector<raster::FixedPoint>& points);

// Blends `colour` over the pixels of rows [rows.begin, rows.end) whose centres the convex
// `polygon` (from appendFanPolygon) covers; with `onFieldOnly`, as blendSpanOnField.
void drawConvexPolygon(std::span<const raster::FixedPoint> polygon, const blend::SpanColour& colour,
                       raster::Rows rows, Image& image, bool onFieldOnly);

}  // namespace scorpius::render
