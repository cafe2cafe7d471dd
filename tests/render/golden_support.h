#pragma once
// Golden-image checks for the render tests. Goldens live in tests/golden/render/<name>.png
// (PNG level 9, NONE filter: the smallest files, rendering-stack.md 2.3). Regenerate them
// after an intended change with scripts/regen-goldens (it sets SCORPIUS_REGEN_GOLDENS=1).

#include <string>

#include "render/image.h"

namespace scorpius::render::testing {

// Compares `actual` with the golden `name` using the default Tolerance (image_compare.h says
// why those numbers). On a mismatch writes
// <build>/golden-failures/<name>_{expected,actual,diff}.png and fails with their paths. With
// SCORPIUS_REGEN_GOLDENS=1 it rewrites the golden instead.
void expectMatchesGolden(const Image& actual, const std::string& name);

}  // namespace scorpius::render::testing
