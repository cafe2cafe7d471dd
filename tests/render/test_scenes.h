#pragma once
// Scenes the render tests and the benchmark share: built in code from the rules of the game,
// so a golden image fails for a renderer change, not for a scene change elsewhere.

#include <cstdint>
#include <filesystem>
#include <memory>

#include "render/draw_list.h"
#include "render/renderer.h"
#include "soccer/frame.h"

namespace scorpius::render::testing {

// 22 sphere agents at kick-off: 11 per side in a 4-4-2 (goalkeeper, four defenders, four
// midfielders, two forwards), the ball on the centre spot, KickOff_Left, names and a score.
Frame sphereKickOff();

// One of every DrawList primitive in both spaces, on several layers and with text anchors.
DrawList overlaySampler();

// About 250 primitives of the kinds overlays emit (pass cones, areas, lines, labels), for the
// benchmark; `phase` moves them so no two frames are the same.
DrawList busyOverlays(const Frame& frame, double phase);

RenderOptions testRenderOptions(CameraKind camera);

// A renderer with testRenderOptions(camera), `cpuScreen` as RenderOptions::cpuScreenOverlays
// and that size; null, with the reason on stderr, when it cannot be made.
std::unique_ptr<Renderer> makeTestRenderer(CameraKind camera, bool cpuScreen, int width = 1280,
                                           int height = 720);

// An image to draw overlays over that is not flat: every colour channel varies along both
// axes; every alpha is `alpha` (0: the bare field the ground pass blends onto).
Image patternedImage(int width, int height, std::uint8_t alpha);

}  // namespace scorpius::render::testing
