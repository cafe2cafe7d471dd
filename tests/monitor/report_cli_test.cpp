// The report commands as a user runs them: snapshot, contact-sheet and video, on the real
// captures and on seeded embedded matches.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "monitor/contact_sheet.h"
#include "render/image_compare.h"
#include "render/png_writer.h"
#include "test_helpers.h"
#include "tests/sanitized_build.h"

namespace {

namespace fs = std::filesystem;
using scorpius::render::Image;

using scorpius::test::CliRun;

CliRun run(const std::string& command) {
  return scorpius::test::runShell(command);
}
CliRun scorpius(const std::string& args) {
  return scorpius::test::runScorpius(args);
}

std::string capture() {
  return scorpius::test::fixture("rcssserver3d-monitor-sample.txt").string();
}

Image png(const fs::path& file) {
  auto image = scorpius::render::decodePng(file);
  EXPECT_TRUE(image) << image.error().message;
  return image ? std::move(image).value() : Image{};
}

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Snapshot, FromTheCaptureIsTheFrameReplayRendersAtThatTime) {
  const fs::path dir = scorpius::test::scratchDir("snapshot-capture");
  const CliRun snap = scorpius("snapshot " + capture() + " --at 5.44 --size 320x180 --camera top" +
                               " --overlays none --out " + (dir / "snap.png").string());
  ASSERT_EQ(snap.exitCode, 0) << snap.output;
  EXPECT_NE(snap.output.find("frame 266 PlayOn 2:1"), std::string::npos) << snap.output;
  // replay's own selection of the same message: the first frame from 5.43 s on is message 266.
  const CliRun replay = scorpius("replay " + capture() + " --from 5.43 --max-frames 1 --size " +
                                 "320x180 --camera top --out " + (dir / "replay").string());
  ASSERT_EQ(replay.exitCode, 0) << replay.output;
  const auto frames = scorpius::test::pngFiles(dir / "replay");
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].filename(), "frame_000266.png");
  const auto same = scorpius::render::compareImages(png(frames[0]), png(dir / "snap.png"), {0, 0});
  EXPECT_TRUE(same.match) << same.summary();
  std::vector<fs::path> written;
  for (const auto& e : fs::directory_iterator(dir)) written.push_back(e.path().filename());
  std::sort(written.begin(), written.end());
  EXPECT_EQ(written, (std::vector<fs::path>{"replay", "snap.png"}));  // no temporary left
}

TEST(Snapshot, OutsideTheSourceOrWithTwoSourcesIsOneLineAndNoFile) {
  const fs::path dir = scorpius::test::scratchDir("snapshot-bad");
  const fs::path out = dir / "x.png";
  const CliRun late =
      scorpius("snapshot " + capture() + " --at 100 --size 64x36 --out " + out.string());
  EXPECT_EQ(late.exitCode, 1);
  EXPECT_EQ(lines(late.output), 1) << late.output;
  EXPECT_NE(late.output.find("ends at t=6.76 s"), std::string::npos) << late.output;
  const CliRun both = scorpius("snapshot " + capture() + " --seed 3 --at 1 --out " + out.string());
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_EQ(lines(both.output), 1) << both.output;
  const CliRun size = scorpius("snapshot --seed 3 --at 1 --size 0x10 --out " + out.string());
  EXPECT_EQ(size.exitCode, 2);
  EXPECT_NE(size.output.find("--size"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Snapshot, AnEmbeddedMatchAtATimeIsTheSameEveryTimeWithItsOverlays) {
  const fs::path dir = scorpius::test::scratchDir("snapshot-seed");
  const std::string common = "snapshot --seed 5 --at 3 --size 320x180 --camera top";
  const CliRun a = scorpius(common + " --out " + (dir / "a.png").string());
  const CliRun b = scorpius(common + " --out " + (dir / "b.png").string());
  const CliRun bare = scorpius(common + " --overlays none --out " + (dir / "bare.png").string());
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  ASSERT_EQ(bare.exitCode, 0) << bare.output;
  EXPECT_NE(a.output.find(" t=3 s"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("22 traces"), std::string::npos) << a.output;
  const Image ia = png(dir / "a.png");
  EXPECT_EQ(ia.rgba, png(dir / "b.png").rgba);  // bit for bit
  const auto overlays = scorpius::render::compareImages(png(dir / "bare.png"), ia);
  EXPECT_FALSE(overlays.match) << "the decision overlays drew nothing";
}

TEST(ContactSheet, AroundTheCapturesGoalHasTheGridItsTilesAndTheEventFramed) {
  const fs::path dir = scorpius::test::scratchDir("sheet-goal");
  const fs::path sheetFile = dir / "goal.png";
  const CliRun r = scorpius("contact-sheet " + capture() + " --event goal --grid 3x3 --size " +
                            "160x90 --camera top --overlays none --out " + sheetFile.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("from t=2.44 to 6.44 s around goal LeftTeam 2:1 at t=5.44 s"),
            std::string::npos)
      << r.output;
  const Image sheet = png(sheetFile);
  const scorpius::cli::SheetGeometry g = scorpius::cli::sheetGeometry({3, 3}, 160, 90);
  ASSERT_EQ(sheet.width, 3 * 160 + 4 * g.margin_px);
  ASSERT_EQ(sheet.height, g.title_px + 3 * (90 + g.caption_px) + 4 * g.margin_px);
  // Tile 7 (row 3, column 1) is the goal's frame: the same pixels as a snapshot at 5.44 s.
  const CliRun snap = scorpius("snapshot " + capture() + " --at 5.44 --size 160x90 --camera top " +
                               "--overlays none --out " + (dir / "at.png").string());
  ASSERT_EQ(snap.exitCode, 0) << snap.output;
  const Image at = png(dir / "at.png");
  const int x0 = g.margin_px;
  const int y0 = g.title_px + g.margin_px + 2 * (90 + g.caption_px + g.margin_px);
  Image tile{160, 90, std::vector<std::uint8_t>(160 * 90 * 4)};
  for (int y = 0; y < 90; ++y) {
    std::copy_n(&sheet.rgba[sheet.pixelOffset(x0, y0 + y)], 160 * 4,
                &tile.rgba[tile.pixelOffset(0, y)]);
  }
  const auto same = scorpius::render::compareImages(at, tile, {0, 0});
  EXPECT_TRUE(same.match) << same.summary();
  // The event's tile is framed in orange; the first tile is not.
  const auto* frame = &sheet.rgba[sheet.pixelOffset(x0 - 1, y0 + 45)];
  EXPECT_GT(frame[0], 200);
  EXPECT_LT(frame[2], 100);
  const auto* plain = &sheet.rgba[sheet.pixelOffset(x0 - 1, g.title_px + g.margin_px + 45)];
  EXPECT_LT(plain[0], 60);
  EXPECT_TRUE(scorpius::test::temporaryFiles(dir).empty());
}

TEST(ContactSheet, AnEmbeddedMatchsKickOffAndAMissingEventAreHandled) {
  const fs::path dir = scorpius::test::scratchDir("sheet-seed");
  const CliRun r = scorpius("contact-sheet --seed 5 --event playmode --grid 2x2 --around 1 " +
                            std::string("--size 128x72 --out ") + (dir / "kick.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("BeforeKickOff -> KickOff_Left"), std::string::npos) << r.output;
  EXPECT_EQ(png(dir / "kick.png").width, scorpius::cli::sheetGeometry({2, 2}, 128, 72).width);
  const CliRun none = scorpius("contact-sheet " + capture() + " --event goal --index 2 --size " +
                               "64x36 --out " + (dir / "none.png").string());
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_EQ(lines(none.output), 1) << none.output;
  EXPECT_NE(none.output.find("has 1 goal event"), std::string::npos) << none.output;
  const CliRun pass = scorpius("contact-sheet " + capture() + " --event pass --size 64x36 --out " +
                               (dir / "pass.png").string());
  EXPECT_EQ(pass.exitCode, 1);
  EXPECT_NE(pass.output.find("--traces"), std::string::npos) << pass.output;
  EXPECT_FALSE(fs::exists(dir / "none.png"));
  EXPECT_FALSE(fs::exists(dir / "pass.png"));
}

int countIn(const std::string& text, const std::string& before, const std::string& after) {
  const auto end = text.find(after);
  if (end == std::string::npos) return -1;
  const auto start = text.rfind(before, end);
  return start == std::string::npos ? -1 : std::stoi(text.substr(start + before.size()));
}

TEST(ContactSheet, TheEmbeddedMatchsGoalsAndPassesAreTheOnesItsStatisticsCount) {
  // The finder must see exactly the goals and passes the match summary reports for the same
  // seed and time: asking for event 99 makes it list how many there were.
  const fs::path dir = scorpius::test::scratchDir("sheet-count");
  const std::string seed = "--seed 1 ";
  const std::string seconds = scorpius::test::kSanitizedBuild ? "8" : "20";
  ASSERT_EQ(scorpius("match " + seed + "--seconds " + seconds + " --no-render --result-json " +
                     (dir / "r.json").string())
                .exitCode,
            0);
  std::ifstream in(dir / "r.json");
  const auto result = nlohmann::json::parse(in);
  int goals = 0;
  int passes = 0;
  for (const char* side : {"left", "right"}) {
    goals += result[side]["goals"].get<int>();
    for (const char* type : {"secure", "normal", "risky"}) {
      passes += result[side]["passes"][type]["kicked"].get<int>();
    }
  }
  const std::string sheet = "contact-sheet " + seed + "--search-seconds " + seconds +
                            " --index 99 --size " + "64x36 --out " + (dir / "x.png").string() +
                            " --event ";
  const CliRun g = scorpius(sheet + "goal");
  EXPECT_EQ(g.exitCode, 1);
  EXPECT_EQ(countIn(g.output, "has ", " goal event"), goals) << g.output;
  const CliRun p = scorpius(sheet + "pass");
  EXPECT_EQ(p.exitCode, 1);
  EXPECT_EQ(countIn(p.output, "has ", " pass event"), passes) << p.output;
}

bool haveFfprobe() {
  return run("command -v ffprobe").exitCode == 0;
}

TEST(Video, ReplayWritesAWholeMp4OfItsFrames) {
  const fs::path dir = scorpius::test::scratchDir("video-replay");
  const fs::path mp4 = dir / "replay.mp4";
  const CliRun r = scorpius("replay " + capture() + " --from 2 --max-frames 12 --size 160x90 " +
                            "--out " + (dir / "frames").string() + " --video " + mp4.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("12 frames at 25 fps"), std::string::npos) << r.output;  // 0.04 s steps
  std::ifstream in(mp4, std::ios::binary);
  std::array<char, 8> head{};
  in.read(head.data(), head.size());
  EXPECT_EQ(std::string(head.data() + 4, 4), "ftyp");  // an ISO BMFF (MP4) file
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_TRUE(e.path() == mp4 || e.path().filename() == "frames") << e.path();
  }
  if (!haveFfprobe()) GTEST_SKIP() << "ffprobe not installed: header checked only";
  const CliRun probe =
      run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
          "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
          mp4.string());
  EXPECT_EQ(probe.output, "h264,160,90,12\n");
}

TEST(Video, WithoutFfmpegTheCommandSaysSoAndWritesNothing) {
  const fs::path dir = scorpius::test::scratchDir("video-noffmpeg");
  ASSERT_EQ(scorpius("replay " + capture() + " --max-frames 2 --size 64x36 --out " +
                     (dir / "frames").string())
                .exitCode,
            0);
  const std::string noPath = "PATH=" + (dir / "nothing-here").string() + " ";
  const CliRun video = run(noPath + SCORPIUS_EXE + " video " + (dir / "frames").string() + " " +
                           (dir / "v.mp4").string());
  EXPECT_EQ(video.exitCode, 1);
  EXPECT_EQ(lines(video.output), 1) << video.output;
  EXPECT_NE(video.output.find("ffmpeg: not found on PATH"), std::string::npos) << video.output;
  const CliRun replay =
      run(noPath + SCORPIUS_EXE + " replay " + capture() + " --size 64x36 --out " +
          (dir / "more").string() + " --video " + (dir / "r.mp4").string());
  EXPECT_EQ(replay.exitCode, 1);
  EXPECT_FALSE(fs::exists(dir / "more"));  // it stopped before rendering anything
  const CliRun badDir = scorpius("video " + (dir / "frames").string() + " " +
                                 (dir / "no" / "such" / "v.mp4").string());
  EXPECT_EQ(badDir.exitCode, 1) << badDir.output;
  EXPECT_EQ(lines(badDir.output), 1) << badDir.output;
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename());
  EXPECT_EQ(left, std::vector<fs::path>{"frames"});
}

}  // namespace
