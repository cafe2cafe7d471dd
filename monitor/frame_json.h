#pragma once
// One Frame as one JSON line: what `scorpius dump` writes for analysis and for checking the
// parser against ground truth.

#include <string>

#include "soccer/frame.h"

namespace scorpius::cli {

std::string frameToJsonLine(const Frame& frame);

}  // namespace scorpius::cli
