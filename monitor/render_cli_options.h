#pragma once
// The options every rendering command shares (replay, monitor, match): output folder, image
// size, camera, MSAA, PNG level and the frame selection.

#include <string>

#include <CLI/CLI.hpp>

#include "monitor/render_loop.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct RenderCliArgs {
  std::string out;
  std::string size = "1280x720";
  std::string camera = "broadcast";
  bool msaa = false;
  int pngLevel = 3;
  int encoderThreads = 1;
  std::uint64_t every = 1;
  double from_s = -1.0;
  double to_s = -1.0;
  bool events = false;
  std::uint64_t maxFrames = 0;
  std::string assetDir;
};

void addRenderOptions(CLI::App& cmd, RenderCliArgs& args, bool outRequired);

// Checks every value and names the bad one: "--size: expected WIDTHxHEIGHT, got '0x10'".
Result<RenderRunOptions> toRunOptions(const RenderCliArgs& args);

// The asset folder: --assets, else $SCORPIUS_ASSETS, else the source tree's assets/.
std::string defaultAssetDir();

}  // namespace scorpius::cli
