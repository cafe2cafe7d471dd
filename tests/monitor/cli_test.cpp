// The `scorpius` executable as a user meets it: exit codes and one-line errors on bad input.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "test_helpers.h"

namespace {

using scorpius::test::CliRun;
using scorpius::test::runScorpius;

std::string log() {
  return scorpius::test::fixture("rcssserver3d-sparkmonitor-sample.log");
}

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(Cli, HelpListsTheCommands) {
  const CliRun r = runScorpius("--help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* c : {"replay", "monitor", "dump", "compare"}) {
    EXPECT_NE(r.output.find(c), std::string::npos) << c;
  }
}

TEST(Cli, ReplayThenCompareAFrameWithItself) {
  const auto out = scorpius::test::scratchDir("cli-replay");
  const CliRun r = runScorpius("replay " + log() + " --out " + out.string() +
                               " --size 320x180 --camera top --max-frames 3");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto files = scorpius::test::pngFiles(out);
  ASSERT_EQ(files.size(), 3U);
  EXPECT_EQ(runScorpius("compare " + files[0].string() + " " + files[0].string()).exitCode, 0);
  const CliRun other = runScorpius("compare " + files[0].string() + " " +
                                   scorpius::test::fixture("README.md").string());
  EXPECT_EQ(other.exitCode, 2) << other.output;  // not a PNG: an error, not a mismatch
  EXPECT_EQ(lineCount(other.output), 1) << other.output;
}

TEST(Cli, DifferentFramesMismatchAndWriteADiff) {
  const auto out = scorpius::test::scratchDir("cli-mismatch");
  ASSERT_EQ(runScorpius("replay " + log() + " --out " + out.string() +
                        " --size 320x180 --from 13 --max-frames 1")
                .exitCode,
            0);
  const auto late = scorpius::test::pngFiles(out).at(0);
  const auto early = out / "early";
  ASSERT_EQ(
      runScorpius("replay " + log() + " --out " + early.string() + " --size 320x180 --max-frames 1")
          .exitCode,
      0);
  const auto first = scorpius::test::pngFiles(early).at(0);
  const auto diff = out / "diff.png";
  const CliRun r =
      runScorpius("compare " + first.string() + " " + late.string() + " --diff " + diff.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("MISMATCH"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(diff));
}

TEST(Cli, BadInputGetsOneLineAndANonZeroExit) {
  const auto out = scorpius::test::scratchDir("cli-bad");
  struct Case {
    std::string args;
    std::string mentions;
  };
  const Case cases[] = {
      {"replay " + log() + " --out " + out.string() + " --camera sideways", "sideways"},
      {"replay " + log() + " --out " + out.string() + " --size 0x0", "--size"},
      {"replay " + log() + " --out " + out.string() + " --size 100000x10", "--size"},
      {"replay /nonexistent.log --out " + out.string(), "/nonexistent.log"},
      {"replay " + log() + " --out /proc/no-such-dir/frames", "/proc/no-such-dir"},
      {"monitor --host 127.0.0.1 --port 1 --reconnect 0 --out " + out.string(), "127.0.0.1:1"},
      {"dump /nonexistent.log", "/nonexistent.log"},
  };
  for (const Case& c : cases) {
    const CliRun r = runScorpius(c.args);
    EXPECT_NE(r.exitCode, 0) << c.args;
    EXPECT_NE(r.output.find(c.mentions), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_LE(lineCount(r.output), 2) << c.args << "\n" << r.output;
  }
  EXPECT_TRUE(scorpius::test::pngFiles(out).empty());
}

TEST(Cli, MatchRendersLogsAndSummarises) {
  const auto out = scorpius::test::scratchDir("cli-match");
  const CliRun r = runScorpius("match --seconds 2 --seed 4 --every 50 --size 320x180 --out " +
                               out.string() + " --result-json " + (out / "result.json").string() +
                               " --traces " + (out / "traces.bin").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("Scorpius"), std::string::npos);
  EXPECT_GE(scorpius::test::pngFiles(out).size(), 2U);
  EXPECT_TRUE(std::filesystem::exists(out / "sparkmonitor.log"));
  EXPECT_TRUE(std::filesystem::exists(out / "result.json"));
  const CliRun dump = runScorpius("dump " + (out / "sparkmonitor.log").string());
  EXPECT_EQ(dump.exitCode, 0) << dump.output;
  // The same match replayed from its log with its traces: overlays from the trace file.
  const auto replayed = out / "replayed";
  const CliRun replay = runScorpius("replay " + (out / "sparkmonitor.log").string() + " --traces " +
                                    (out / "traces.bin").string() + " --focus L9 --size 320x180" +
                                    " --every 5 --out " + replayed.string());
  EXPECT_EQ(replay.exitCode, 0) << replay.output;
  EXPECT_GE(scorpius::test::pngFiles(replayed).size(), 2U);
  const CliRun badTraces =
      runScorpius("replay " + log() + " --traces " + log() + " --out " + (out / "bad").string());
  EXPECT_EQ(badTraces.exitCode, 1) << badTraces.output;
  EXPECT_EQ(lineCount(badTraces.output), 1) << badTraces.output;
  const CliRun bad = runScorpius("match --left nobody --no-render");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("nobody"), std::string::npos) << bad.output;
  EXPECT_EQ(lineCount(bad.output), 1) << bad.output;
}

TEST(Cli, DumpWritesOneJsonLinePerFrame) {
  const CliRun r = runScorpius("dump " + log() + " --every 10");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(lineCount(r.output), 13 + 1);  // 13 frames + the summary line on stderr
  EXPECT_NE(r.output.find("\"team_left\":\"LeftTeam\""), std::string::npos);
}

}  // namespace
