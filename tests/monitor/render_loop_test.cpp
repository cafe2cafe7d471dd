// The render loop end to end on real captures: OSMesa frames, PNG files, index.jsonl.

#include <gtest/gtest.h>

#include <sstream>

#include "monitor/file_source.h"
#include "monitor/render_loop.h"
#include "render/png_writer.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

RenderRunOptions smallRun(const std::filesystem::path& out) {
  RenderRunOptions o;
  o.render.width = 320;
  o.render.height = 180;
  o.render.assetDir = SCORPIUS_ASSET_DIR;
  o.sink.dir = out;
  o.sink.fsyncEachFile = false;
  return o;
}

Result<RunSummary> replay(
    const std::string& fixtureName, const RenderRunOptions& o,
    const std::function<bool()>& stop = [] { return false; }) {
  auto source = openFileSource(test::fixture(fixtureName));
  if (!source) return source.error();
  std::ostringstream log;
  return renderStream(**source, o, stop, log);
}

TEST(RenderLoop, ReplaysTheRealLogEveryTenthRecord) {
  const auto out = test::scratchDir("replay-every-10");
  auto o = smallRun(out);
  o.selection.every = 10;
  const auto run = replay("rcssserver3d-sparkmonitor-sample.log", o);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->payloads, 130U);
  EXPECT_EQ(run->badMessages, 0U);
  EXPECT_EQ(run->framesWritten, 13U);
  const auto index = test::readJsonLines(out / "index.jsonl");
  ASSERT_EQ(index.size(), 13U);
  EXPECT_EQ(index.front()["cycle"], 0);
  EXPECT_EQ(index.back()["cycle"], 120);
  EXPECT_EQ(index.back()["play_mode"], "KickOff_Left");  // fixtures README 2.3
  const auto files = test::pngFiles(out);
  ASSERT_EQ(files.size(), 13U);
  for (const auto& f : files) {
    auto img = render::decodePng(f);
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->width, 320);
    EXPECT_EQ(img->height, 180);
  }
  EXPECT_TRUE(test::temporaryFiles(out).empty());
}

TEST(RenderLoop, EventsOnlyKeepsPlayModeChangesAndGoals) {
  // Monitor capture: play mode 0 -> 1 at message 131, -> 3 at 181, score 2:1 from 266.
  const auto out = test::scratchDir("replay-events");
  auto o = smallRun(out);
  o.selection.eventsOnly = true;
  const auto run = replay("rcssserver3d-monitor-sample.txt", o);
  ASSERT_TRUE(run) << run.error().message;
  const auto index = test::readJsonLines(out / "index.jsonl");
  ASSERT_EQ(index.size(), 3U);
  EXPECT_EQ(index[0]["cycle"], 131);
  EXPECT_EQ(index[0]["play_mode"], "KickOff_Left");
  EXPECT_EQ(index[1]["cycle"], 181);
  EXPECT_EQ(index[1]["play_mode"], "PlayOn");
  EXPECT_EQ(index[2]["cycle"], 266);
  EXPECT_EQ(index[2]["score_left"], 2);
  EXPECT_EQ(index[2]["score_right"], 1);
}

TEST(RenderLoop, TimeRangeSelectsGameTime) {
  const auto out = test::scratchDir("replay-range");
  auto o = smallRun(out);
  o.selection.from_s = 5.0;
  o.selection.to_s = 6.0;
  const auto run = replay("rcssserver3d-sparkmonitor-sample.log", o);
  ASSERT_TRUE(run) << run.error().message;
  const auto index = test::readJsonLines(out / "index.jsonl");
  ASSERT_FALSE(index.empty());
  for (const auto& line : index) {
    EXPECT_GE(line["time"].get<double>(), 5.0);
    EXPECT_LE(line["time"].get<double>(), 6.0);
  }
  EXPECT_EQ(index.size(), 5U);  // the recorder step is 0.2 s: 5.12, 5.32, ..., 5.92
}

TEST(RenderLoop, AStopRequestFinishesTheFramesInFlightAndTheIndex) {
  const auto out = test::scratchDir("replay-stop");
  auto o = smallRun(out);
  int asked = 0;
  const auto run = replay("rcssserver3d-sparkmonitor-sample.log", o, [&] { return ++asked > 20; });
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_GT(run->framesWritten, 0U);
  EXPECT_LT(run->framesWritten, 130U);
  EXPECT_EQ(test::pngFiles(out).size(), run->framesWritten);
  EXPECT_EQ(test::readJsonLines(out / "index.jsonl").size(), run->framesWritten);
  EXPECT_TRUE(test::temporaryFiles(out).empty());
}

TEST(RenderLoop, AnUnwritableOutputFolderFailsBeforeRendering) {
  auto o = smallRun("/proc/scorpius-cannot-write-here");
  const auto run = replay("rcssserver3d-sparkmonitor-sample.log", o);
  ASSERT_FALSE(run);
  EXPECT_NE(run.error().message.find("/proc/scorpius-cannot-write-here"), std::string::npos);
}

}  // namespace
}  // namespace scorpius::cli
