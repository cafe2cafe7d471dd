#pragma once
// Golden-image checks for the render and overlay tests. Render goldens live in
// tests/golden/render/<name>.png, overlay goldens in tests/golden/overlays/ (PNG level 9, NONE
// filter: the smallest files, rendering-stack.md 2.3). Regenerate them after an intended change
// with scripts/regen-goldens (it sets SCORPIUS_REGEN_GOLDENS=1).

#include <filesystem>
#include <string>

#include "render/image.h"

namespace scorpius::render::testing {

// Where a suite's goldens live, and the prefix its failure files get in the shared
// <build>/golden-failures/ folder (so two suites' "all" never overwrite each other).
struct GoldenFolder {
  std::filesystem::path dir;
  std::string failurePrefix;
};

// tests/golden/render, no prefix.
GoldenFolder renderGoldens();

// Compares `actual` with the golden `name` using the default Tolerance (image_compare.h says
// why those numbers). On a mismatch writes
// <build>/golden-failures/<prefix><name>_{expected,actual,diff}.png and fails with their paths.
// With SCORPIUS_REGEN_GOLDENS=1 it rewrites the golden instead.
void expectMatchesGolden(const Image& actual, const std::string& name,
                         const GoldenFolder& folder = renderGoldens());

}  // namespace scorpius::render::testing
