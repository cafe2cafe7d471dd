#pragma once
// Turns a DrawList into unlit vertex ranges: discs, cones and polygons become triangle fans,
// lines keep their pixel width as GL wide lines (ribbons for the CPU's ground overlays), text
// becomes glyph quads. World-space text is placed upright at its projected point, so labels
// stay legible from every camera.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/font_atlas.h"
#include "render/vertex_batch.h"

namespace scorpius::render {

// World overlays are lifted this far above their points so ground primitives do not fight
// with the grass in the depth test; 1 cm is 20x the depth resolution at 30 m (24-bit, near 0.1).
inline constexpr float kOverlayLift_m = 0.01f;

struct Viewport {
  int width = 0;
  int height = 0;
};

// Projects a world point to pixels (top-left origin); nullopt when behind the camera.
std::optional<Eigen::Vector2f> projectToScreen(const CameraView& camera, const Viewport& viewport,
                                               const Eigen::Vector3f& world);

// Appends every command of `list`, in ascending layer order (stable), to `batch`.
void tessellateOverlays(const DrawList& list, const CameraView& camera, const Viewport& viewport,
                        FontAtlas& fonts, VertexBatch& batch);
// The same for commands already in draw order (the renderer's split around the background).
void tessellateCommands(const std::vector<const DrawCmd*>& ordered, const CameraView& camera,
                        const Viewport& viewport, FontAtlas& fonts, VertexBatch& batch);

// Ground commands (flat on the grass, render/ground_overlays.h) as Screen triangles in pixels
// for the CPU compositor: lines become ribbons of their pixel width, every vertex is projected
// as GL projects it. `scratch` holds the world triangles on the way. False, with `out`
// unusable, when a vertex is behind the camera (GL would clip it) or absurdly far off-screen:
// the renderer then leaves the ground to GL.
bool tessellateGroundOnScreen(const std::vector<const DrawCmd*>& ground, const CameraView& camera,
                              const Viewport& viewport, FontAtlas& fonts, VertexBatch& scratch,
                              VertexBatch& out);

}  // namespace scorpius::render
