#include "overlay_golden.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include <gtest/gtest.h>

#include "render/image_compare.h"
#include "render/png_writer.h"

namespace scorpius::overlays::testing {
namespace {

using render::PngFilter;
using render::PngOptions;

const std::filesystem::path kGoldenDir =
    std::filesystem::path(SCORPIUS_TEST_DIR) / ".." / "golden" / "overlays";
const std::filesystem::path kFailureDir =
    std::filesystem::path(SCORPIUS_BINARY_DIR) / "golden-failures";

bool regenerating() {
  const char* value = std::getenv("SCORPIUS_REGEN_GOLDENS");
  return value != nullptr && std::string_view(value) == "1";
}

void writePng(const render::Image& image, const std::filesystem::path& path,
              const PngOptions& options) {
  auto png = render::encodePng(image, options);
  ASSERT_TRUE(png.ok()) << png.error().message;
  auto written = render::writeFileAtomically(path, *png);
  ASSERT_TRUE(written.ok()) << written.error().message;
}

}  // namespace

void expectMatchesGolden(const render::Image& actual, const std::string& name) {
  const std::filesystem::path golden = kGoldenDir / (name + ".png");
  if (regenerating()) {
    std::filesystem::create_directories(kGoldenDir);
    writePng(actual, golden, PngOptions{9, PngFilter::None});
    std::printf("regenerated %s\n", golden.lexically_normal().c_str());
    return;
  }
  auto expected = render::decodePng(golden);
  ASSERT_TRUE(expected.ok()) << expected.error().message
                             << " (run with SCORPIUS_REGEN_GOLDENS=1 to create it)";
  const render::CompareResult result = render::compareImages(*expected, actual);
  if (result.match) return;
  std::filesystem::create_directories(kFailureDir);
  const std::string base = (kFailureDir / ("overlays_" + name)).string();
  writePng(*expected, base + "_expected.png", PngOptions{});
  writePng(actual, base + "_actual.png", PngOptions{});
  writePng(result.diff, base + "_diff.png", PngOptions{});
  ADD_FAILURE() << "golden " << name << " differs: " << result.summary() << "\n  expected: " << base
                << "_expected.png\n  actual:   " << base << "_actual.png\n  diff:     " << base
                << "_diff.png";
}

}  // namespace scorpius::overlays::testing
