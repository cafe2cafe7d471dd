#pragma once
// Screen-space labels the renderer adds itself, built as a DrawList so they go through the same
// path as any overlay: a number disc above each player and the HUD (team names, score, clock,
// half, play mode).

#include <string>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/overlay_tessellator.h"
#include "soccer/frame.h"

namespace scorpius::render {

// "mm:ss" of game time, truncated to whole seconds.
std::string formatClock(double time_s);

void appendPlayerNumbers(const Frame& frame, const CameraView& camera, const Viewport& viewport,
                         DrawList& out);
void appendHud(const Frame& frame, const Viewport& viewport, FontAtlas& fonts, DrawList& out);

}  // namespace scorpius::render
