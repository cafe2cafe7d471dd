#pragma once
// Golden images of the overlay tests, in tests/golden/overlays/<name>.png. The mechanism is the
// render tests' (tests/render/golden_support.h): SCORPIUS_REGEN_GOLDENS=1 rewrites the goldens;
// on a mismatch <build>/golden-failures/overlays_<name>_{expected,actual,diff}.png are written.

#include <string>

#include "render/image.h"

namespace scorpius::overlays::testing {

void expectMatchesGolden(const render::Image& actual, const std::string& name);

}  // namespace scorpius::overlays::testing
