// FrameSink: numbered atomic PNGs, index.jsonl in order, errors that stop the run cleanly.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "render/frame_sink.h"
#include "soccer/play_mode.h"

namespace scorpius::render {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  fs::path dir = fs::path(SCORPIUS_BINARY_DIR) / "render-test-tmp" / name;
  fs::remove_all(dir);
  return dir;
}

FrameSinkOptions options(const fs::path& dir, int threads = 1, int queue = 3) {
  FrameSinkOptions o;
  o.dir = dir;
  o.encoderThreads = threads;
  o.queueCapacity = queue;
  return o;
}

FrameInfo cycle(std::uint64_t n) {
  FrameInfo info;
  info.cycle = n;
  info.playMode = "PlayOn";
  return info;
}

Image solid(std::uint8_t value) {
  return Image{16, 9, std::vector<std::uint8_t>(std::size_t{16} * 9 * 4, value)};
}

std::vector<nlohmann::json> readIndex(const fs::path& dir) {
  std::ifstream in(dir / "index.jsonl");
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(FrameSink, WritesNumberedFramesAndAnOrderedIndex) {
  const fs::path dir = freshDir("sink-ok") / "nested";
  auto sink = FrameSink::create(options(dir, 2, 2));
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  for (int i = 0; i < 12; ++i) {
    const PlayMode mode = i < 6 ? PlayMode::KickOffLeft : PlayMode::PlayOn;
    FrameInfo info{static_cast<std::uint64_t>(100 + i), 0.04 * i, 1,
                   std::string(playModeName(mode)),     i / 6,    0};
    ASSERT_TRUE((*sink)->submit(solid(static_cast<std::uint8_t>(i * 20)), info).ok());
  }
  ASSERT_TRUE((*sink)->finish().ok());
  const auto index = readIndex(dir);
  ASSERT_EQ(index.size(), 12U);
  for (int i = 0; i < 12; ++i) {
    const auto& line = index[static_cast<std::size_t>(i)];
    EXPECT_EQ(line["file"], FrameSink::fileNameFor(100 + i));
    EXPECT_DOUBLE_EQ(line["time"].get<double>(), 0.04 * i);
    EXPECT_EQ(line["play_mode"], i < 6 ? "KickOff_Left" : "PlayOn");
    EXPECT_EQ(line["score_left"], i / 6);
    auto image = decodePng(dir / line["file"].get<std::string>());
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image->rgba[0], i * 20);
  }
  EXPECT_EQ(FrameSink::fileNameFor(123), "frame_000123.png");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename().string()[0] != '.';
  EXPECT_EQ(files, 13U);  // 12 frames + index, and no temporaries or probe left
}

TEST(FrameSink, UnwritableFolderIsOneClearLine) {
  const fs::path dir = freshDir("sink-file");
  fs::create_directories(dir);
  std::ofstream(dir / "plain-file") << "x";
  auto sink = FrameSink::create(options(dir / "plain-file" / "frames"));
  ASSERT_FALSE(sink.ok());
  EXPECT_EQ(sink.error().message, (dir / "plain-file" / "frames").string() +
                                      ": cannot create output folder: Not a directory");
}

TEST(FrameSink, AWriteErrorFailsLaterSubmitsAndLeavesNoPartialFile) {
  const fs::path dir = freshDir("sink-vanish");
  auto sink = FrameSink::create(options(dir, 1, 1));
  ASSERT_TRUE(sink.ok());
  ASSERT_TRUE((*sink)->submit(solid(1), cycle(1)).ok());
  fs::remove_all(dir);  // the folder disappears under the running sink
  Status last = Ok{};
  for (std::uint64_t n = 2; n < 50 && last.ok(); ++n) {
    last = (*sink)->submit(solid(2), cycle(n));
  }
  const Status finished = (*sink)->finish();
  ASSERT_FALSE(finished.ok());
  EXPECT_NE(finished.error().message.find("No such file or directory"), std::string::npos)
      << finished.error().message;
  EXPECT_FALSE(last.ok());
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_FALSE((*sink)->submit(solid(3), cycle(99)).ok());
}

TEST(FrameSink, RejectsBadOptions) {
  EXPECT_EQ(FrameSink::create(options(freshDir("sink-opts"), 0)).error().message,
            "frame sink: encoder threads 0 is not in 1..64");
}

}  // namespace
}  // namespace scorpius::render

namespace scorpius::render {
namespace {

TEST(FrameSink, IndexLinesStayValidJsonForAnyText) {
  const std::filesystem::path dir =
      std::filesystem::path(SCORPIUS_BINARY_DIR) / "render-test-tmp" / "sink-escape";
  std::filesystem::remove_all(dir);
  FrameSinkOptions o;
  o.dir = dir;
  auto sink = FrameSink::create(o);
  ASSERT_TRUE(sink.ok());
  FrameInfo info;
  info.cycle = 7;
  info.time_s = 0.1 + 0.2;  // 0.30000000000000004: must read back bit for bit
  info.playMode = "odd \"mode\"\\\n";
  ASSERT_TRUE((*sink)->submit(Image{2, 2, std::vector<std::uint8_t>(16, 9)}, info).ok());
  ASSERT_TRUE((*sink)->finish().ok());
  std::ifstream in(dir / "index.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto json = nlohmann::json::parse(line);
  EXPECT_EQ(json["play_mode"], info.playMode);
  EXPECT_EQ(json["time"].get<double>(), info.time_s);
  EXPECT_EQ(json["cycle"], 7);
}

// drain() returns once every frame so far is on disk and indexed, and the sink keeps going.
TEST(FrameSink, DrainWaitsForEverySubmittedFrameAndKeepsTheSinkOpen) {
  const fs::path dir = freshDir("sink-drain");
  auto sink = FrameSink::create(options(dir, 2, 2));
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  for (std::uint64_t round = 0; round < 3; ++round) {
    for (std::uint64_t i = 0; i < 5; ++i) {
      ASSERT_TRUE((*sink)->submit(solid(static_cast<std::uint8_t>(i)), cycle(round * 5 + i)).ok());
    }
    ASSERT_TRUE((*sink)->drain().ok());
    EXPECT_EQ(readIndex(dir).size(), (round + 1) * 5);
    EXPECT_TRUE(fs::exists(dir / FrameSink::fileNameFor(round * 5 + 4)));
  }
  ASSERT_TRUE((*sink)->finish().ok());
  EXPECT_TRUE((*sink)->drain().ok());  // nothing left to wait for
}

}  // namespace
}  // namespace scorpius::render
