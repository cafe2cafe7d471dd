#pragma once
// The result of an embedded match for people (a small table) and for scripts (JSON).

#include <iosfwd>
#include <string>

#include "monitor/embedded_match.h"
#include "soccer/result.h"

namespace scorpius::cli {

void printMatchSummary(const EmbeddedMatch& match, std::uint64_t seed, std::ostream& out);
std::string matchResultJson(const EmbeddedMatch& match, std::uint64_t seed);

}  // namespace scorpius::cli
