// `dump`'s JSON lines against the ground truth of fixtures README 1.3 (message 299).

#include <gtest/gtest.h>

#include <cmath>

#include "monitor/frame_json.h"
#include "protocol/capture_reader.h"
#include "protocol/monitor_decoder.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

struct Expected {
  const char* side;
  int unum;
  int type;
  double x, y, z;
};

TEST(FrameJson, FinalPosesOfTheRealCaptureMatchTheReadme) {
  auto capture = protocol::readMonitorCapture(test::fixture("rcssserver3d-monitor-sample.txt"));
  ASSERT_TRUE(capture) << capture.error().message;
  protocol::MonitorDecoder decoder;
  for (const auto& m : capture->messages) ASSERT_TRUE(decoder.decode(m.payload));
  const auto line = nlohmann::json::parse(frameToJsonLine(decoder.frame()));
  EXPECT_EQ(line["index"], 299);
  EXPECT_EQ(line["team_left"], "LeftTeam");
  EXPECT_EQ(line["team_right"], "RightTeam");
  EXPECT_EQ(line["score_left"], 2);
  EXPECT_EQ(line["play_mode"], "PlayOn");
  EXPECT_NEAR(line["ball"][0].get<double>(), 1.395, 1e-3);
  EXPECT_NEAR(line["ball"][1].get<double>(), 0.797, 1e-3);
  const Expected expected[] = {
      {"left", 1, 0, -1.000, -1.000, 0.384}, {"left", 2, 1, -3.967, 0.024, 0.421},
      {"left", 3, 2, -5.975, -1.030, 0.384}, {"right", 1, 0, 3.895, 0.972, 0.384},
      {"right", 2, 1, 3.000, 3.000, 0.400},  {"right", 3, 2, 6.006, -1.034, 0.384},
  };
  ASSERT_EQ(line["players"].size(), 6U);
  for (const Expected& e : expected) {
    bool found = false;
    for (const auto& p : line["players"]) {
      if (p["side"] != e.side || p["unum"] != e.unum) continue;
      found = true;
      EXPECT_EQ(p["type"], e.type);
      EXPECT_EQ(p["kind"], "nao");
      EXPECT_NEAR(p["pos"][0].get<double>(), e.x, 1.5e-3) << e.side << e.unum;
      EXPECT_NEAR(p["pos"][1].get<double>(), e.y, 1.5e-3) << e.side << e.unum;
      EXPECT_NEAR(p["pos"][2].get<double>(), e.z, 1.5e-3) << e.side << e.unum;
      const double heading = p["heading_deg"].get<double>();
      if (std::string(e.side) == "left" && e.unum != 2) {
        EXPECT_NEAR(heading, 0.0, 10.0);
      }
    }
    EXPECT_TRUE(found) << e.side << e.unum;
  }
}

}  // namespace
}  // namespace scorpius::cli
