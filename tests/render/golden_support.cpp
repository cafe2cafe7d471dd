#include "golden_support.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include <gtest/gtest.h>

#include "render/image_compare.h"
#include "render/png_writer.h"

namespace scorpius::render::testing {
namespace {

const std::filesystem::path kFailureDir =
    std::filesystem::path(SCORPIUS_BINARY_DIR) / "golden-failures";

bool regenerating() {
  const char* value = std::getenv("SCORPIUS_REGEN_GOLDENS");
  return value != nullptr && std::string_view(value) == "1";
}

void writePng(const Image& image, const std::filesystem::path& path, const PngOptions& options) {
  auto png = encodePng(image, options);
  ASSERT_TRUE(png.ok()) << png.error().message;
  auto written = writeFileAtomically(path, *png);
  ASSERT_TRUE(written.ok()) << written.error().message;
}

}  // namespace

GoldenFolder renderGoldens() {
  return {std::filesystem::path(SCORPIUS_SOURCE_DIR) / "tests" / "golden" / "render", ""};
}

void expectMatchesGolden(const Image& actual, const std::string& name, const GoldenFolder& folder) {
  const std::filesystem::path golden = folder.dir / (name + ".png");
  if (regenerating()) {
    std::filesystem::create_directories(folder.dir);
    writePng(actual, golden, PngOptions{9, PngFilter::None});
    std::printf("regenerated %s\n", golden.lexically_normal().c_str());
    return;
  }
  auto expected = decodePng(golden);
  ASSERT_TRUE(expected.ok()) << expected.error().message
                             << " (run scripts/regen-goldens to create it)";
  const CompareResult result = compareImages(*expected, actual);
  if (result.match) return;
  std::filesystem::create_directories(kFailureDir);
  const auto base = kFailureDir / (folder.failurePrefix + name);
  writePng(*expected, base.string() + "_expected.png", PngOptions{});
  writePng(actual, base.string() + "_actual.png", PngOptions{});
  writePng(result.diff, base.string() + "_diff.png", PngOptions{});
  ADD_FAILURE() << "golden " << name << " differs: " << result.summary()
                << "\n  expected: " << base.string()
                << "_expected.png\n  actual:   " << base.string()
                << "_actual.png\n  diff:     " << base.string() << "_diff.png";
}

}  // namespace scorpius::render::testing
