// The report pieces on real captures: the frame at a game time, the events a contact sheet is
// centred on, the tiles' times and the sheet's layout.

#include <gtest/gtest.h>

#include <sstream>

#include "monitor/contact_sheet.h"
#include "monitor/event_finder.h"
#include "monitor/report_source.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

std::unique_ptr<ReportSource> fixtureSource(const std::string& name) {
  ReportSourceArgs args;
  args.log = test::fixture(name).string();
  auto source = ReportSource::open(args, 0.0);
  EXPECT_TRUE(source) << source.error().message;
  return source ? std::move(source).value() : nullptr;
}

const Player* robot(const Frame& f, Side side, int unum) {
  for (const Player& p : f.players) {
    if (p.id.side == side && p.id.unum == unum) return &p;
  }
  return nullptr;
}

TEST(ReportCapture, TheFrameAtATimeIsTheLastOneAtOrBeforeIt) {
  // Monitor capture (README 1.2): score 2:1 from message 266 (t = 5.44), game time 6.75999 at
  // the last message 299, frozen at 0 through message 130.
  auto source = fixtureSource("rcssserver3d-monitor-sample.txt");
  ASSERT_TRUE(source);
  std::ostringstream log;
  const Capture cap = captureAt(*source, {0.0, 5.43, 5.44, 6.76}, log);
  ASSERT_EQ(cap.frames.size(), 4U);
  for (const auto& f : cap.frames) ASSERT_TRUE(f);
  EXPECT_EQ(cap.frames[0]->frame.index, 130U);  // the clock stood at 0 until the kick-off
  EXPECT_EQ(cap.frames[0]->frame.game.playMode, PlayMode::BeforeKickOff);
  EXPECT_EQ(cap.frames[0]->frame.players.size(), 6U);
  EXPECT_EQ(cap.frames[1]->frame.game.scoreLeft, 0);
  EXPECT_EQ(cap.frames[2]->frame.index, 266U);
  EXPECT_EQ(cap.frames[2]->frame.game.scoreLeft, 2);
  EXPECT_EQ(cap.frames[2]->frame.game.scoreRight, 1);
  const Frame& last = cap.frames[3]->frame;
  EXPECT_EQ(last.index, 299U);
  EXPECT_NEAR(last.game.time_s, 6.75999, 1e-6);
  EXPECT_NEAR(last.ball.pos_m.x(), 1.3950, 1e-3);  // README 1.3 final poses
  EXPECT_NEAR(last.ball.pos_m.y(), 0.7973, 1e-3);
  const Player* r2 = robot(last, Side::Right, 2);
  ASSERT_NE(r2, nullptr);
  EXPECT_NEAR(r2->pos_m.x(), 3.0, 1e-3);
  EXPECT_NEAR(r2->pos_m.y(), 3.0, 1e-3);
  EXPECT_TRUE(cap.frames[3]->traces.empty());  // a log without --traces has none
}

TEST(ReportCapture, ALossyLogShowsNoPlayModeChangeBeforeItIsLogged) {
  // sparkmonitor log (README 2.3): time 0.12 at record 61, but play_mode 1 only from record 66.
  auto source = fixtureSource("rcssserver3d-sparkmonitor-sample.log");
  ASSERT_TRUE(source);
  std::ostringstream log;
  const Capture cap = captureAt(*source, {0.12, 1.12}, log);
  ASSERT_TRUE(cap.frames[0] && cap.frames[1]);
  EXPECT_EQ(cap.frames[0]->frame.game.playMode, PlayMode::BeforeKickOff);
  EXPECT_EQ(cap.frames[1]->frame.game.playMode, PlayMode::KickOffLeft);
  EXPECT_FALSE(cap.frames[0]->frame.players.empty());
}

std::vector<MatchEvent> eventsIn(const std::string& fixture, EventKind kind) {
  auto source = fixtureSource(fixture);
  EventFinder finder(kind);
  std::ostringstream log;
  source->scan(
      -1.0,
      [&](const Frame& f) {
        finder.observe(
            f, [&] { return source->traces(f); }, source->passesKicked());
        return true;
      },
      log);
  return finder.events();
}

TEST(ReportEvents, GoalsAndPlayModeChangesOfTheMonitorCapture) {
  const auto goals = eventsIn("rcssserver3d-monitor-sample.txt", EventKind::Goal);
  ASSERT_EQ(goals.size(), 1U);
  EXPECT_NEAR(goals[0].time_s, 5.44, 1e-3);
  EXPECT_EQ(goals[0].label, "goal LeftTeam 2:1");
  const auto modes = eventsIn("rcssserver3d-monitor-sample.txt", EventKind::PlayMode);
  ASSERT_EQ(modes.size(), 2U);
  EXPECT_NEAR(modes[0].time_s, 0.04, 1e-3);
  EXPECT_EQ(modes[0].label, "BeforeKickOff -> KickOff_Left");
  EXPECT_NEAR(modes[1].time_s, 2.04, 1e-3);
  EXPECT_EQ(modes[1].label, "KickOff_Left -> PlayOn");
  EXPECT_TRUE(eventsIn("rcssserver3d-monitor-sample.txt", EventKind::Pass).empty());
}

TEST(ReportEvents, TheLossyLogChangesPlayModeOnceAtRecord66) {
  const auto modes = eventsIn("rcssserver3d-sparkmonitor-sample.log", EventKind::PlayMode);
  ASSERT_EQ(modes.size(), 1U);
  EXPECT_NEAR(modes[0].time_s, 1.12, 1e-3);
  EXPECT_TRUE(eventsIn("rcssserver3d-sparkmonitor-sample.log", EventKind::Goal).empty());
}

TEST(ReportEvents, EventNamesParseAndBadOnesSayWhatIsExpected) {
  EXPECT_EQ(parseEventKind("pass").value(), EventKind::Pass);
  const auto bad = parseEventKind("corner");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "--event: expected goal, pass or playmode, got 'corner'");
}

DecisionTrace passing(Side side, int unum, int receiver) {
  DecisionTrace t;
  t.player = {side, static_cast<std::uint8_t>(unum)};
  t.action = "Pass";
  PassCandidateTrace c;
  c.receiver = {side, static_cast<std::uint8_t>(receiver)};
  c.type = PassType::Risky;
  t.pass.evaluated = true;
  t.pass.candidates = {PassCandidateTrace{}, c};
  t.pass.chosen = 1;
  return t;
}

DecisionTrace positioning(Side side, int unum) {
  DecisionTrace t;
  t.player = {side, static_cast<std::uint8_t>(unum)};
  t.action = "Position";
  return t;
}

Frame at(double t) {
  Frame f;
  f.game.time_s = t;
  f.game.playMode = PlayMode::PlayOn;
  return f;
}

TEST(ReportEvents, ATracedPassIsTheLastFrameItsKickerStillSaidPass) {
  // A trace file's view: L7 decides to pass to L9 at 1.0 and 1.2 s, then positions again.
  EventFinder finder(EventKind::Pass);
  const std::vector<std::vector<DecisionTrace>> traces = {
      {positioning(Side::Left, 7)},
      {passing(Side::Left, 7, 9), positioning(Side::Right, 2)},
      {passing(Side::Left, 7, 9), positioning(Side::Right, 2)},
      {positioning(Side::Left, 7), positioning(Side::Right, 2)}};
  for (std::size_t i = 0; i < traces.size(); ++i) {
    finder.observe(
        at(0.8 + 0.2 * static_cast<double>(i)), [&] { return traces[i]; }, std::nullopt);
  }
  ASSERT_EQ(finder.events().size(), 1U);
  EXPECT_NEAR(finder.events()[0].time_s, 1.2, 1e-9);
  EXPECT_EQ(finder.events()[0].label, "pass L7 -> L9 (Risky)");
}

TEST(ReportEvents, AKickedPassIsTheCycleTheMatchCountedIt) {
  // An embedded match's view: the right team's pass counter goes 0 -> 1 at 2.04 s.
  EventFinder finder(EventKind::Pass);
  int asked = 0;
  const std::vector<DecisionTrace> now = {passing(Side::Left, 3, 4), passing(Side::Right, 5, 8)};
  auto traces = [&] {
    ++asked;
    return now;
  };
  finder.observe(at(2.0), traces, std::array<int, 2>{0, 0});
  finder.observe(at(2.02), traces, std::array<int, 2>{0, 0});
  finder.observe(at(2.04), traces, std::array<int, 2>{0, 1});
  ASSERT_EQ(finder.events().size(), 1U);
  EXPECT_NEAR(finder.events()[0].time_s, 2.04, 1e-9);
  EXPECT_EQ(finder.events()[0].label, "pass R5 -> R8 (Risky)");
  EXPECT_EQ(asked, 1);  // traces are copied only when a pass was kicked
}

TEST(ContactSheetPlan, TilesCentreOnTheEventAsFarAsTheSourceReaches) {
  // The capture's goal at 5.44 s with data from 0 to 6.76 s: 0.5 s apart, two tiles after it.
  const TilePlan late = planTiles(5.44, 0.0, 6.76, 2.0, 9);
  ASSERT_EQ(late.times_s.size(), 9U);
  EXPECT_EQ(late.eventTile, 6U);
  EXPECT_DOUBLE_EQ(late.times_s[6], 5.44);
  EXPECT_NEAR(late.times_s.front(), 2.44, 1e-9);
  EXPECT_NEAR(late.times_s.back(), 6.44, 1e-9);
  const TilePlan middle = planTiles(30.0, 0.0, 60.0, 2.0, 9);
  EXPECT_EQ(middle.eventTile, 4U);
  EXPECT_NEAR(middle.times_s.front(), 28.0, 1e-9);
  const TilePlan shortSource = planTiles(1.0, 0.5, 1.2, 2.0, 9);  // room for one tile before
  EXPECT_EQ(shortSource.times_s.size(), 2U);
  EXPECT_EQ(shortSource.eventTile, 1U);
}

TEST(ContactSheetGrid, BadGridsNameTheOption) {
  EXPECT_EQ(parseGrid("4x2").value().columns, 4);
  EXPECT_FALSE(parseGrid("3"));
  EXPECT_FALSE(parseGrid("0x3"));
  EXPECT_NE(parseGrid("11x1").error().message.find("--grid"), std::string::npos);
}

render::Image solid(int w, int h, std::uint8_t value) {
  render::Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 4), value)};
  return image;
}

TEST(ContactSheetCompose, TilesSitInReadingOrderWithCaptionsUnderThem) {
  auto text = TextRaster::open("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  ASSERT_TRUE(text) << text.error().message;
  const SheetGrid grid{2, 2};
  std::vector<SheetTile> tiles = {{solid(80, 45, 200), "t=1.00 s", false},
                                  {solid(80, 45, 100), "t=2.00 s", true},
                                  {solid(80, 45, 50), "t=3.00 s", false}};
  auto sheet = composeContactSheet(tiles, grid, "title", **text);
  ASSERT_TRUE(sheet) << sheet.error().message;
  const SheetGeometry g = sheetGeometry(grid, 80, 45);
  EXPECT_EQ(sheet->width, 2 * 80 + 3 * g.margin_px);
  EXPECT_EQ(sheet->height, g.title_px + 2 * (45 + g.caption_px) + 3 * g.margin_px);
  auto at = [&](int x, int y) { return sheet->rgba[sheet->pixelOffset(x, y)]; };
  const int top = g.title_px + g.margin_px;
  EXPECT_EQ(at(g.margin_px + 40, top + 20), 200);                                   // tile 1
  EXPECT_EQ(at(2 * g.margin_px + 80 + 40, top + 20), 100);                          // tile 2
  EXPECT_EQ(at(g.margin_px + 40, top + 45 + g.caption_px + g.margin_px + 20), 50);  // tile 3
  const int blankY = top + 45 + g.caption_px + g.margin_px + 20;  // cell 4 stays blank
  EXPECT_EQ(at(2 * g.margin_px + 80 + 40, blankY), 28);
  int captionInk = 0;  // the caption strip under tile 1 holds light text
  for (int y = top + 45; y < top + 45 + g.caption_px; ++y) {
    for (int x = g.margin_px; x < g.margin_px + 80; ++x) captionInk += at(x, y) > 120 ? 1 : 0;
  }
  EXPECT_GT(captionInk, 10);
  tiles[2].image = solid(81, 45, 0);
  EXPECT_FALSE(composeContactSheet(tiles, grid, "title", **text));
}

}  // namespace
}  // namespace scorpius::cli
