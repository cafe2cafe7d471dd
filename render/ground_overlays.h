#pragma once
// Ground overlays in the still-camera background. While the camera holds still the renderer
// restores a saved copy of sky, grass and markings instead of drawing them; the overlays at the
// bottom of the draw order that lie flat on the grass (strategic areas, the section band, ...)
// and have not changed since the previous frame can be part of that copy too, so the frame
// pays for their translucent fill only when they change. Drawing them before the players also
// puts the players and the nets over them, as in the world. Only a prefix of the draw order is
// taken, so the blending order of the overlays among themselves stays that of the commands.

#include <cstddef>
#include <vector>

#include "render/draw_list.h"

namespace scorpius::render {

struct GroundPrefix {
  std::vector<const DrawCmd*> ordered;  // every command in draw order (layer, then insertion)
  // Indices into `ordered` of the ground commands before the first world shape that is not on
  // the ground. Screen commands and world text (drawn in the screen pass) do not end it.
  std::vector<std::size_t> ground;
};

// The draw order of `list` (pointers into it) and its ground prefix.
GroundPrefix findGroundPrefix(const DrawList& list);

// Same colour, layer, space and shape (the Source is only a label and does not count).
bool sameDrawing(const DrawCmd& a, const DrawCmd& b);

// How many leading ground commands of `prefix` equal `previous`, one for one.
std::size_t commonGroundCount(const GroundPrefix& prefix, const std::vector<DrawCmd>& previous);

// The first `count` ground commands of `prefix`, in draw order.
std::vector<const DrawCmd*> groundCommands(const GroundPrefix& prefix, std::size_t count);

// Copies of the first `count` ground commands of `prefix`.
std::vector<DrawCmd> groundCopies(const GroundPrefix& prefix, std::size_t count);

}  // namespace scorpius::render
