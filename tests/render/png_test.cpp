// PNG encoding and the atomic write: exact round trips, clear errors, never a partial file.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "render/png_writer.h"

namespace scorpius::render {
namespace {

namespace fs = std::filesystem;

Image gradient(int w, int h) {
  Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 4))};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t o = image.pixelOffset(x, y);
      image.rgba[o] = static_cast<std::uint8_t>(x * 7);
      image.rgba[o + 1] = static_cast<std::uint8_t>(y * 13);
      image.rgba[o + 2] = static_cast<std::uint8_t>((x * y) & 255);
      image.rgba[o + 3] = 255;
    }
  }
  return image;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(SCORPIUS_BINARY_DIR) / "render-test-tmp" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Png, RoundTripIsExactForEveryFilterAndLevel) {
  const Image image = gradient(67, 31);
  const fs::path dir = freshDir("png-roundtrip");
  for (const PngFilter filter :
       {PngFilter::None, PngFilter::Up, PngFilter::Paeth, PngFilter::All}) {
    for (const int level : {0, 3, 9}) {
      auto png = encodePng(image, PngOptions{level, filter});
      ASSERT_TRUE(png.ok()) << png.error().message;
      ASSERT_TRUE(writeFileAtomically(dir / "a.png", *png).ok());
      auto decoded = decodePng(dir / "a.png");
      ASSERT_TRUE(decoded.ok()) << decoded.error().message;
      EXPECT_EQ(decoded->width, 67);
      EXPECT_EQ(decoded->rgba, image.rgba);
    }
  }
}

TEST(Png, StartsWithThePngSignatureAndHoldsRgb) {
  auto png = encodePng(gradient(8, 8));
  ASSERT_TRUE(png.ok());
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png->begin()));
  EXPECT_EQ((*png)[25], 2);  // IHDR colour type 2 = RGB (alpha dropped: frames are opaque)
}

TEST(Png, BadInputGivesOneLine) {
  EXPECT_EQ(encodePng(Image{2, 2, {}}).error().message,
            "png: image of 2x2 with 0 bytes is not a valid RGBA image");
  EXPECT_EQ(encodePng(gradient(2, 2), PngOptions{12, PngFilter::Up}).error().message,
            "png: compression level 12 is not in 0..9");
  auto missing = decodePng("/nonexistent/x.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message.rfind("/nonexistent/x.png: cannot read PNG", 0), 0U);
  const fs::path dir = freshDir("png-bad");
  std::ofstream(dir / "text.png") << "not a png at all";
  auto text = decodePng(dir / "text.png");
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find("text.png"), std::string::npos);
}

TEST(AtomicWrite, LeavesOnlyTheFinishedFile) {
  const fs::path dir = freshDir("atomic-ok");
  const std::vector<std::uint8_t> bytes(100000, 7);
  ASSERT_TRUE(writeFileAtomically(dir / "frame_000001.png", bytes).ok());
  ASSERT_TRUE(writeFileAtomically(dir / "frame_000001.png", bytes).ok());  // replaces
  EXPECT_EQ(entries(dir), std::vector<std::string>{"frame_000001.png"});
  EXPECT_EQ(fs::file_size(dir / "frame_000001.png"), 100000U);
  EXPECT_EQ(fs::status(dir / "frame_000001.png").permissions() & fs::perms::others_read,
            fs::perms::others_read);
}

TEST(AtomicWrite, MissingFolderNamesTheFile) {
  auto written = writeFileAtomically("/nonexistent-dir/frame.png", {1, 2, 3});
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().message,
            "/nonexistent-dir/frame.png: cannot create temporary file: No such file or directory");
}

// A full disk, simulated with a file-size limit (root ignores permissions but not rlimits):
// the write fails half-way, and neither the temporary nor the target may remain.
TEST(AtomicWrite, FailedWriteRemovesTheTemporary) {
  const fs::path dir = freshDir("atomic-full");
  std::signal(SIGXFSZ, SIG_IGN);  // get EFBIG from write() instead of the default kill
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  auto written = writeFileAtomically(dir / "big.png", std::vector<std::uint8_t>(50000, 1));
  setrlimit(RLIMIT_FSIZE, &old);
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().message, (dir / "big.png").string() + ": write failed: File too large");
  EXPECT_TRUE(entries(dir).empty());
}

}  // namespace
}  // namespace scorpius::render
