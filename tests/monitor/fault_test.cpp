// Faults a user meets with the real binary on the real log (issue 9): the output disk fills up,
// SIGINT/SIGTERM arrive during a long render, the log ends mid-line. Each run is a child
// process; afterwards the output folder must hold only whole, decodable PNGs and an index whose
// every line names one of them. (The server vanishing mid-message is live_source_test.cpp.)

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "child_process.h"
#include "render/png_writer.h"
#include "test_helpers.h"

namespace scorpius::test {
namespace {

const std::string kLog = "rcssserver3d-sparkmonitor-sample.log";  // 130 records, 130 frames

std::vector<std::string> replayArgs(const std::filesystem::path& log,
                                    const std::filesystem::path& out, const std::string& size) {
  return {"replay", log.string(), "--out", out.string(), "--size", size, "--png-level", "0"};
}

// Every index line names a PNG that exists and decodes at the run's size; returns the lines.
std::size_t checkOutputFolder(const std::filesystem::path& out, int width, int height) {
  EXPECT_TRUE(temporaryFiles(out).empty()) << "a partial file was left in " << out;
  std::set<std::string> pngs;
  for (const auto& p : pngFiles(out)) {
    auto image = render::decodePng(p);
    EXPECT_TRUE(image) << image.error().message;
    if (image) {
      EXPECT_EQ(image->width, width);
      EXPECT_EQ(image->height, height);
    }
    pngs.insert(p.filename().string());
  }
  const std::string index = readFile(out / "index.jsonl");
  EXPECT_TRUE(index.empty() || index.back() == '\n') << "the index ends mid-line";
  const auto lines = readJsonLines(out / "index.jsonl");
  for (const auto& line : lines) {
    EXPECT_TRUE(pngs.count(line["file"].get<std::string>())) << line.dump();
  }
  return lines.size();
}

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

// 64x36 frames at level 0 are 7 KB each; an 8 KiB file limit lets every PNG through but stops
// index.jsonl (about 130 bytes a line) after some 60 frames, mid-line.
TEST(Faults, TheDiskFillingUpWhileIndexingKeepsWholeFilesAndAWholeIndex) {
  const auto out = scratchDir("fault-disk-full-index");
  const auto log = out.parent_path() / "fault-disk-full-index.out";
  Child child(SCORPIUS_EXE, replayArgs(fixture(kLog), out, "64x36"), {8192, log});
  ASSERT_TRUE(child.valid());
  ASSERT_TRUE(child.wait(120));
  const std::string output = readFile(log);
  EXPECT_EQ(child.exitCode(), 1) << output;
  EXPECT_NE(output.find("index.jsonl: write failed: File too large; the index keeps the "),
            std::string::npos)
      << output;
  EXPECT_EQ(lineCount(output), 1) << output;
  const std::size_t indexed = checkOutputFolder(out, 64, 36);
  EXPECT_GT(indexed, 10U);
  EXPECT_LT(indexed, 130U);
  EXPECT_NE(output.find("keeps the " + std::to_string(indexed) + " frames"), std::string::npos)
      << output;
}

// 320x180 frames at level 0 are 170 KB: over a 64 KiB limit the first PNG cannot be written.
TEST(Faults, TheDiskFullAtTheFirstFrameFailsInOneLineAndLeavesNoPartialFile) {
  const auto out = scratchDir("fault-disk-full-png");
  const auto log = out.parent_path() / "fault-disk-full-png.out";
  Child child(SCORPIUS_EXE, replayArgs(fixture(kLog), out, "320x180"), {65536, log});
  ASSERT_TRUE(child.valid());
  ASSERT_TRUE(child.wait(120));
  const std::string output = readFile(log);
  EXPECT_EQ(child.exitCode(), 1) << output;
  EXPECT_NE(output.find("frame_000000.png: write failed: File too large"), std::string::npos)
      << output;
  EXPECT_EQ(lineCount(output), 1) << output;
  EXPECT_TRUE(pngFiles(out).empty());
  EXPECT_EQ(checkOutputFolder(out, 320, 180), 0U);
}

// A stop signal once a few frames exist: the frame in flight is finished (or never started),
// the index is written, the summary counts exactly the frames on disk, and the exit code is 0.
void stopDuringRender(int signo, const std::string& name) {
  const auto out = scratchDir(name);
  const auto log = out.parent_path() / (name + ".out");
  Child child(SCORPIUS_EXE, replayArgs(fixture(kLog), out, "960x540"), {std::nullopt, log});
  ASSERT_TRUE(child.valid());
  while (child.running() && pngFiles(out).size() < 3) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  child.signal(signo);
  ASSERT_TRUE(child.wait(120));
  const std::string output = readFile(log);
  EXPECT_EQ(child.exitCode(), 0) << output;
  const std::size_t indexed = checkOutputFolder(out, 960, 540);
  EXPECT_EQ(indexed, pngFiles(out).size());
  EXPECT_GE(indexed, 3U);
  EXPECT_LT(indexed, 130U) << "the signal came after the run had finished";
  EXPECT_NE(output.find("scorpius replay: " + std::to_string(indexed) + " frames in "),
            std::string::npos)
      << output;
}

TEST(Faults, SigtermDuringALongRenderFinishesTheFrameInFlightAndTheIndex) {
  stopDuringRender(SIGTERM, "fault-sigterm");
}

TEST(Faults, SigintDuringALongRenderFinishesTheFrameInFlightAndTheIndex) {
  stopDuringRender(SIGINT, "fault-sigint");
}

// The real log cut 100 bytes before its end: 129 whole records render, the cut one is named in
// one warning line, and the exit code stays 0 because every whole record was rendered.
TEST(Faults, ALogEndingMidLineRendersEveryWholeLineAndNamesTheCut) {
  const auto out = scratchDir("fault-cut-log");
  const auto cut = out.parent_path() / "fault-cut.log";
  const std::string all = readFile(fixture(kLog));
  std::ofstream(cut, std::ios::binary) << all.substr(0, all.size() - 100);
  const auto log = out.parent_path() / "fault-cut-log.out";
  Child child(SCORPIUS_EXE, replayArgs(cut, out, "64x36"), {std::nullopt, log});
  ASSERT_TRUE(child.valid());
  ASSERT_TRUE(child.wait(120));
  const std::string output = readFile(log);
  EXPECT_EQ(child.exitCode(), 0) << output;
  EXPECT_EQ(checkOutputFolder(out, 64, 36), 129U);
  const std::string warning =
      "scorpius: warning: " + cut.string() + ":130: record cut short at the end of the file (";
  EXPECT_NE(output.find(warning), std::string::npos) << output;
  EXPECT_EQ(lineCount(output), 2) << output;  // the warning and the summary
  EXPECT_NE(output.find("129 frames in"), std::string::npos) << output;
}

}  // namespace
}  // namespace scorpius::test
