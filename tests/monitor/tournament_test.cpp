// Tournaments as a user runs them: the real binary plays short seeded matches on two threads,
// writes matches.json / matches.csv / summary.json, and split runs merge to the same bytes.
// Records are per team: in side-swapped matches team A's numbers are the right side's.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "monitor/embedded_match.h"
#include "monitor/sim_setup.h"
#include "monitor/tournament_play.h"
#include "monitor/tournament_report.h"
#include "monitor/tournament_summary.h"
#include "render/png_writer.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

constexpr const char* kSeconds = "5";  // game seconds per test match (kick-off included)

using scorpius::test::CliRun;
using scorpius::test::runScorpius;

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun tournament(const std::string& seeds, const std::string& jobs,
                  const std::filesystem::path& out) {
  return runScorpius("tournament --seeds " + seeds + " --seconds " + kSeconds + " --jobs " + jobs +
                     " --out " + out.string());
}

TEST(Tournament, SeedListsParseAndBadItemsAreNamed) {
  EXPECT_EQ(parseSeedList("1..3,7").value(), (std::vector<std::uint64_t>{1, 2, 3, 7}));
  EXPECT_EQ(parseSeedList("42").value(), (std::vector<std::uint64_t>{42}));
  for (const char* bad : {"5..3", "1,1", "2..x", "", "3,2"}) {
    const auto r = parseSeedList(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find("--seeds"), std::string::npos) << r.error().message;
  }
  EXPECT_TRUE(swappedForSeed(2));
  EXPECT_FALSE(swappedForSeed(1));
}

TEST(Tournament, TwoProcessesAndSplitRunsWriteTheSameFiles) {
  const auto dir = test::scratchDir("tournament-split");
  const CliRun both = tournament("1..2", "2", dir / "both");
  ASSERT_EQ(both.exitCode, 0) << both.output;
  EXPECT_NE(both.output.find("scorpius vs baseline, 2 matches"), std::string::npos) << both.output;
  ASSERT_EQ(tournament("1", "1", dir / "one").exitCode, 0);
  ASSERT_EQ(tournament("2", "1", dir / "two").exitCode, 0);
  const CliRun merge =
      runScorpius("tournament-merge " + (dir / "two").string() + " " +
                  (dir / "one" / "matches.json").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(merge.exitCode, 0) << merge.output;
  for (const char* file : {"matches.json", "matches.csv", "summary.json"}) {
    const std::string single = readFile(dir / "both" / file);
    EXPECT_FALSE(single.empty()) << file;
    EXPECT_EQ(single, readFile(dir / "merged" / file)) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "both" / ".matches"));  // the children's folder
  // The CSV: a header, then seed 1 with team A on the left and seed 2 with team A on the right.
  std::istringstream csv(readFile(dir / "both" / "matches.csv"));
  std::string header, first, second, extra;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_FALSE(std::getline(csv, extra));
  EXPECT_EQ(header.rfind("seed,team_a_side,a_goals,a_shots,a_kicks,a_passes_secure,", 0), 0U);
  EXPECT_EQ(first.rfind("1,left,", 0), 0U) << first;
  EXPECT_EQ(second.rfind("2,right,", 0), 0U) << second;
  const auto summary = nlohmann::json::parse(readFile(dir / "both" / "summary.json"));
  EXPECT_EQ(summary["matches"], 2);
  EXPECT_EQ(summary["seeds"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(summary["wins"].get<int>() + summary["draws"].get<int>() + summary["losses"].get<int>(),
            2);
}

// Team A (scorpius) plays right for seed 2: its record must be the right side's MatchStats.
TEST(Tournament, ASwappedMatchIsReportedPerTeam) {
  TournamentPlan plan;
  plan.setup = {"scorpius", "baseline", 5.0};
  plan.params = simParamsFor("").value();
  plan.assetDir = SCORPIUS_ASSET_DIR;
  const auto record = playTournamentMatch(plan, 2);
  ASSERT_TRUE(record) << record.error().message;
  EXPECT_TRUE(record->swapped);

  MatchConfig c;
  c.params = plan.params;
  c.seed = 2;
  c.seconds = 5.0;
  c.left = agent::baselineTeam("Baseline", SCORPIUS_ASSET_DIR);
  c.right = agent::scorpiusTeam("Scorpius", SCORPIUS_ASSET_DIR);
  auto match = EmbeddedMatch::create(c);
  ASSERT_TRUE(match) << match.error().message;
  while (!(*match)->finished()) ASSERT_TRUE((*match)->step());
  const TeamStats& right = (*match)->stats().team(Side::Right);
  const TeamStats& left = (*match)->stats().team(Side::Left);
  EXPECT_EQ(record->a.kicks, right.kicks);
  EXPECT_EQ(record->b.kicks, left.kicks);
  EXPECT_EQ(record->a.possessionCycles, right.possessionCycles);
  EXPECT_EQ(record->b.possessionCycles, left.possessionCycles);
  EXPECT_EQ(record->a.passes, right.passes);
  // Our per-section counts add up to MatchStats' strategy totals for the same team.
  for (std::size_t k = 0; k < kStrategies; ++k) {
    std::uint64_t a = 0, b = 0;
    for (const auto& sec : record->a.strategyBySection) a += sec[k];
    for (const auto& sec : record->b.strategyBySection) b += sec[k];
    EXPECT_EQ(a, right.strategyDecisions[k]) << kStrategyNames[k];
    EXPECT_EQ(b, left.strategyDecisions[k]) << kStrategyNames[k];
    // The baseline is the paper's previous version: Careful for ever.
    if (k != 1) {
      EXPECT_EQ(b, 0U) << kStrategyNames[k];
    }
  }
  EXPECT_GT(right.strategyDecisions[1] + right.strategyDecisions[2], 0U);
}

std::string paperKeeperProfile() {
  return std::string(SCORPIUS_ASSET_DIR) + "/profiles/embedded-paper-keeper.json";
}

// 20 s matches, scorpius against baseline, on the paper-keeper profile.
TournamentPlan paperKeeperPlan() {
  TournamentPlan plan;
  plan.setup = {"scorpius", "baseline", 20.0};
  plan.params = simParamsFor(paperKeeperProfile()).value();
  plan.assetDir = SCORPIUS_ASSET_DIR;
  plan.serverProfile = paperKeeperProfile();
  return plan;
}

// A tournament on another server profile plays both teams with that server's body too (its
// catch reach, and so the opponent keeper's reach the shooters assume), as `scorpius match
// --profile` does; without it the same seed plays another match.
TEST(Tournament, AProfilesTeamsPlayWithItsBody) {
  const std::string profile = paperKeeperProfile();
  const TournamentPlan plan = paperKeeperPlan();
  const auto record = playTournamentMatch(plan, 1);
  ASSERT_TRUE(record) << record.error().message;

  const auto play = [&](const std::string& teamsProfile) {
    MatchConfig c;
    c.params = plan.params;
    c.seed = 1;
    c.seconds = plan.setup.seconds;
    c.left = agent::scorpiusTeam("Scorpius", SCORPIUS_ASSET_DIR);
    c.right = agent::baselineTeam("Baseline", SCORPIUS_ASSET_DIR);
    c.left.serverProfile = c.right.serverProfile = teamsProfile;
    auto match = EmbeddedMatch::create(c);
    EXPECT_TRUE(match) << match.error().message;
    while (match && !(*match)->finished()) EXPECT_TRUE((*match)->step());
    return (*match)->stats().team(Side::Left);
  };
  const TeamStats withBody = play(profile);
  EXPECT_EQ(record->a.kicks, withBody.kicks);
  EXPECT_EQ(record->a.shots, withBody.shots);
  EXPECT_EQ(record->a.possessionCycles, withBody.possessionCycles);
  const TeamStats withoutBody = play("");
  EXPECT_TRUE(withoutBody.kicks != withBody.kicks || withoutBody.shots != withBody.shots ||
              withoutBody.possessionCycles != withBody.possessionCycles)
      << "20 s on the paper's keeper should differ with and without the teams' body";
}

// match, snapshot and contact-sheet build their match with embeddedMatchConfig: on a profile it
// must be the tournament's match of the same seed (the teams play with the profile's body).
TEST(Tournament, EveryCommandPlaysAProfilesSeedAsTheTournamentDoes) {
  const std::string profile = paperKeeperProfile();
  const TournamentPlan plan = paperKeeperPlan();
  const auto record = playTournamentMatch(plan, 3);
  ASSERT_TRUE(record) << record.error().message;

  auto config = embeddedMatchConfig(
      {.profile = profile, .seed = 3, .seconds = 20.0, .assetDir = SCORPIUS_ASSET_DIR});
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_EQ(config->left.serverProfile, profile);
  EXPECT_EQ(config->right.serverProfile, profile);
  auto match = EmbeddedMatch::create(*config);
  ASSERT_TRUE(match) << match.error().message;
  while (!(*match)->finished()) ASSERT_TRUE((*match)->step());
  const TeamStats a = (*match)->stats().team(Side::Left);
  EXPECT_EQ(record->a.kicks, a.kicks);
  EXPECT_EQ(record->a.shots, a.shots);
  EXPECT_EQ(record->a.possessionCycles, a.possessionCycles);

  EmbeddedMatchSpec missing;
  missing.profile = "/nonexistent.json";
  EXPECT_NE(embeddedMatchConfig(missing).error().message.find("--profile: "), std::string::npos);
  EmbeddedMatchSpec unknownPart;
  unknownPart.left = "scorpius:-nothing";
  unknownPart.assetDir = SCORPIUS_ASSET_DIR;
  EXPECT_NE(embeddedMatchConfig(unknownPart).error().message.find("--left: unknown part 'nothing'"),
            std::string::npos);
}

TEST(Tournament, BadInputFailsWithOneLineAndNoFiles) {
  const auto dir = test::scratchDir("tournament-bad");
  CliRun r =
      runScorpius("tournament --seeds 1 --left scorpius:-nothing --out " + (dir / "x").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--left: unknown part 'nothing'"), std::string::npos) << r.output;
  r = runScorpius("tournament --seeds 3..1 --out " + (dir / "x").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("'3..1': range runs backwards"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  std::ofstream(dir / "broken.json") << "{\"format\": \"scorpius-tournament 1\", \"matches\": [";
  r = runScorpius("tournament-merge " + (dir / "broken.json").string() + " --out " +
                  (dir / "m").string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("broken.json: not valid JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "m"));
}

TEST(Tournament, ResultFilesNameTheBadMatchAndMergeRefusesMixedRuns) {
  const std::string text =
      R"({"format": "scorpius-tournament 1", "team_a": "scorpius", "team_b": "baseline",
          "seconds": 600, "matches": [{"swapped": false}]})";
  const auto r = parseResultsJson(text, "run7/matches.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("run7/matches.json: match 1: ", 0), 0U) << r.error().message;
  EXPECT_NE(r.error().message.find("'seed'"), std::string::npos) << r.error().message;
  TournamentResults x = paperTable1();
  TournamentResults y = paperTable1();
  EXPECT_NE(mergeResults({x, y}).error().message.find("seed 1 is in more than one file"),
            std::string::npos);
  y.setup.seconds = 300.0;
  for (MatchRecord& m : y.matches) m.seed += 10;
  EXPECT_FALSE(mergeResults({x, y}));
  y.setup.seconds = x.setup.seconds;
  y.setup.profile = "embedded-paper-keeper";
  const auto mixed = mergeResults({x, y});
  ASSERT_FALSE(mixed);
  EXPECT_NE(mixed.error().message.find("profile embedded-paper-keeper"), std::string::npos)
      << mixed.error().message;
}

TEST(Tournament, ResultFilesKeepTheProfileAndOldFilesAreTheEmbeddedOnes) {
  TournamentResults r = paperTable1();
  r.setup.profile = "embedded-paper-keeper";
  const auto back = parseResultsJson(resultsJson(r), "m.json");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->setup.profile, "embedded-paper-keeper");
  EXPECT_EQ(resultsJson(*back), resultsJson(r));
  // Files written before the key existed were all played on the embedded profile.
  const auto old = parseResultsJson(
      R"({"format": "scorpius-tournament 1", "team_a": "scorpius", "team_b": "baseline",
          "seconds": 600, "matches": []})",
      "old.json");
  ASSERT_TRUE(old) << old.error().message;
  EXPECT_EQ(old->setup.profile, "embedded");
}

TournamentResults asRun(TournamentResults r, const std::string& a, const std::string& b) {
  r.setup.teamA = a;
  r.setup.teamB = b;
  return r;
}

// Every block fillResultsDoc writes, each holding `body`.
std::string docWithEveryBlock(const std::string& body) {
  std::string doc = "# Results\n";
  for (const char* b :
       {"setup", "table1", "summary", "passes", "strategy", "ablation", "keeper", "sweep",
        "goal-rate-table1", "goal-rate-summary", "goal-rate-ablation", "goal-rate-seeds"}) {
    doc += std::string("<!-- results:") + b + " -->\n" + body + "<!-- /results:" + b + " -->\n";
  }
  return doc;
}

TEST(TournamentReport, FillsEveryBlockFromTheRunsAndNamesAMissingOne) {
  const std::string doc = docWithEveryBlock("old\n");
  const TournamentResults main = asRun(paperTable1(), "scorpius", "baseline");
  const TournamentResults variant = asRun(paperTable1(), "scorpius:-strategy", "baseline");
  // The same teams on another profile: only the keeper table reads it.
  TournamentResults keeper = asRun(paperTable1(), "scorpius", "baseline");
  keeper.setup.profile = "embedded-paper-keeper";
  for (MatchRecord& m : keeper.matches) m.a.goals += 5;
  TournamentResults keeperVariant = asRun(keeper, "scorpius:-strategy", "baseline");
  const auto filled = fillResultsDoc(doc, {keeper, keeperVariant, main, variant});
  ASSERT_TRUE(filled) << filled.error().message;
  EXPECT_EQ(filled->find("old"), std::string::npos);
  EXPECT_NE(filled->find("| 1 | 2 | 0 | 1 (left) | 2 | 0 |"), std::string::npos) << *filled;
  EXPECT_NE(filled->find("| Average | 2.6 | 0.6 | 5 matches | 2.60 | 0.60 |"), std::string::npos);
  EXPECT_NE(filled->find("| scorpius:-strategy | 2.60 | 0.60 | 2.00 [1.12, 2.88] | 0.062 |"
                         " not run |"),
            std::string::npos)
      << *filled;
  // The keeper table: the main run first, then the other profile's runs in their order.
  const auto mainRow = filled->find(
      "| scorpius | embedded | 5 | 2.60 | 0.60 | 2.00 [1.12, 2.88] | 5 / 0 / 0 | 0.062 |");
  const auto keeperRow =
      filled->find("| scorpius | embedded-paper-keeper | 5 | 7.60 | 0.60 | 7.00 [");
  const auto variantRow = filled->find("| scorpius:-strategy | embedded-paper-keeper | 5 | 7.60");
  ASSERT_NE(mainRow, std::string::npos) << *filled;
  ASSERT_NE(keeperRow, std::string::npos) << *filled;
  ASSERT_NE(variantRow, std::string::npos) << *filled;
  EXPECT_LT(mainRow, keeperRow);
  EXPECT_LT(keeperRow, variantRow);
  const auto block = [&](const std::string& name) {
    const auto from = filled->find("<!-- results:" + name + " -->");
    return filled->substr(from, filled->find("<!-- /results:" + name + " -->") - from);
  };
  for (const char* b : {"table1", "summary", "ablation"}) {
    EXPECT_EQ(block(b).find("7.60"), std::string::npos) << b << " read the keeper study's run";
  }
  // Without goal-rate or sweep runs those blocks say so.
  EXPECT_NE(block("goal-rate-table1")
                .find("Not run: no scorpius-vs-baseline run on profile "
                      "embedded-paper-goal-rate."),
            std::string::npos);
  EXPECT_NE(block("sweep").find("| not run |"), std::string::npos);
  EXPECT_NE(block("goal-rate-seeds").find("| not run |"), std::string::npos);
  // Filling again gives the same doc: the markers stay.
  EXPECT_EQ(fillResultsDoc(*filled, {keeper, keeperVariant, main, variant}).value(), *filled);
  const auto missing = fillResultsDoc("# no blocks\n", {main});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("<!-- results:setup -->"), std::string::npos);
  EXPECT_FALSE(fillResultsDoc(doc, {variant}));  // no scorpius-vs-baseline run
}

TEST(TournamentReport, TheGoalRateBlocksAndTheSweepReadTheirOwnProfiles) {
  const std::string doc = docWithEveryBlock("");
  const TournamentResults main = asRun(paperTable1(), "scorpius", "baseline");
  TournamentResults rate = main;
  rate.setup.profile = "embedded-paper-goal-rate";
  for (MatchRecord& m : rate.matches) m.b.goals += 1;  // 2.6 : 1.6
  TournamentResults rateVariant = asRun(rate, "scorpius:-say", "scorpius");
  // Sweep rows come sorted by margin whatever the order of the runs; other teams are skipped.
  std::vector<TournamentResults> runs = {main, rate, rateVariant};
  for (const auto& [margin, extra] : {std::pair{"0.8", 0}, {"0.062", 3}, {"0.2", 1}}) {
    TournamentResults r = main;
    r.setup.profile = std::string("embedded-margin-") + margin;
    for (MatchRecord& m : r.matches) m.a.goals += extra;
    runs.push_back(r);
  }
  runs.push_back(asRun(runs.back(), "baseline", "baseline"));
  const auto filled = fillResultsDoc(doc, runs);
  ASSERT_TRUE(filled) << filled.error().message;
  const auto block = [&](const std::string& name) {
    const auto from = filled->find("<!-- results:" + name + " -->");
    return filled->substr(from, filled->find("<!-- /results:" + name + " -->") - from);
  };
  // The goal-rate Table 1 and summary are the goal-rate run's, not the main run's.
  EXPECT_NE(block("goal-rate-table1").find("| 1 | 2 | 0 | 1 (left) | 2 | 1 |"), std::string::npos)
      << block("goal-rate-table1");
  EXPECT_NE(block("goal-rate-summary").find("| goals against | 0.60 [-0.08, 1.28] | 1.60 ["),
            std::string::npos)
      << block("goal-rate-summary");
  EXPECT_NE(block("goal-rate-ablation").find("| scorpius:-say | not run |  |  |  | 2.60 | 1.60 |"),
            std::string::npos)
      << block("goal-rate-ablation");
  EXPECT_EQ(block("table1").find("| 1 (left) | 2 | 1 |"), std::string::npos) << "read another run";
  // Sweep: total goals per match first, margins ascending, one row per scorpius run.
  const std::string sweep = block("sweep");
  const auto low = sweep.find("| 0.062 | 5 | 6.20 | 5.60 | 0.60 |");
  const auto mid = sweep.find("| 0.200 | 5 | 4.20 | 3.60 | 0.60 |");
  const auto high = sweep.find("| 0.800 | 5 | 3.20 | 2.60 | 0.60 |");
  ASSERT_NE(low, std::string::npos) << sweep;
  ASSERT_NE(mid, std::string::npos) << sweep;
  ASSERT_NE(high, std::string::npos) << sweep;
  EXPECT_LT(low, mid);
  EXPECT_LT(mid, high);
  EXPECT_EQ(sweep.find("| 0.200 |", mid + 1), std::string::npos) << "the baseline pair counted";
}

TEST(TournamentReport, SweepMarginsComeFromTheProfileName) {
  EXPECT_EQ(sweepMargin("embedded-margin-0.2"), 0.2);
  EXPECT_EQ(sweepMargin("embedded-margin-0.062"), 0.062);
  EXPECT_EQ(sweepMargin("embedded-margin-"), std::nullopt);
  EXPECT_EQ(sweepMargin("embedded-margin-0.2x"), std::nullopt);
  EXPECT_EQ(sweepMargin("embedded-paper-goal-rate"), std::nullopt);
  EXPECT_EQ(sweepMargin("embedded"), std::nullopt);
}

// The embedded profile with another catch margin, named as scripts/results names the sweep's.
std::filesystem::path writeSweepProfile(const std::filesystem::path& dir, const std::string& m) {
  std::string json = readFile(std::string(SCORPIUS_ASSET_DIR) + "/profiles/embedded.json");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = json.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) json.replace(at, from.size(), to);
  };
  replace("\"name\": \"embedded\"", "\"name\": \"embedded-margin-" + m + "\"");
  replace("\"catch\": {\n    \"margin_m\": 0.8", "\"catch\": {\n    \"margin_m\": " + m);
  auto path = dir / ("margin-" + m + ".json");
  std::ofstream(path) << json;
  return path;
}

// The sweep figure from real runs: written whole, and a run of another profile is refused by
// name before any figure is written.
TEST(TournamentReport, TheSweepFigureIsDrawnFromSweepRunsAndRefusesOthers) {
  const auto dir = scorpius::test::scratchDir("sweep_figure");
  const auto profile = writeSweepProfile(dir, "0.3");
  const auto play =
      runScorpius("tournament --seeds 1..2 --seconds " + std::string(kSeconds) +
                  " --jobs 2 --profile " + profile.string() + " --out " + (dir / "sweep").string());
  ASSERT_EQ(play.exitCode, 0) << play.output;
  const auto main = tournament("1..2", "2", dir / "main");
  ASSERT_EQ(main.exitCode, 0) << main.output;
  const std::string exe = RESULTS_FIGURES_EXE;
  const auto figures = [&](const std::string& out, const std::string& sweepRun) {
    std::filesystem::create_directories(dir / out);
    return scorpius::test::runShell(exe + " " + (dir / "main").string() + " " +
                                    (dir / out).string() + " " + sweepRun + " 2>&1");
  };
  const auto drawn = figures("ok", (dir / "sweep").string());
  ASSERT_EQ(drawn.exitCode, 0) << drawn.output;
  const auto png = render::decodePng(dir / "ok" / "results_catch_margin_sweep.png");
  ASSERT_TRUE(png) << png.error().message;
  EXPECT_GT(png->width, 800);
  const auto refused = figures("refused", (dir / "main").string());
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.output.find("profile 'embedded' is not a sweep profile"), std::string::npos)
      << refused.output;
  EXPECT_TRUE(scorpius::test::pngFiles(dir / "refused").empty());
}

TEST(TournamentReport, TheGoalFrameReplaysTeamAsFirstGoalOnItsSide) {
  TournamentResults run = asRun(paperTable1(), "scorpius", "baseline");
  EXPECT_FALSE(goalMatchArgs(run));  // the paper's table has no goal times
  run.matches[1].seed = 4;           // even: team A on the right
  run.matches[1].swapped = true;
  run.matches[1].b.goalTimes_s = {12.0};
  EXPECT_EQ(goalMatchArgs(run).value(), "--seed 4 --left baseline --right scorpius --at 12.00");
  run.matches[1].a.goalTimes_s = {250.5};
  EXPECT_EQ(goalMatchArgs(run).value(), "--seed 4 --left baseline --right scorpius --at 250.50");
}

// A second run of the same teams on later seeds is the held-out check: the tables read the run
// from the lowest seed whatever the order of the runs, and the seeds block lists both.
TEST(TournamentReport, AHeldOutRunOnLaterSeedsIsListedApartFromTheMainRun) {
  const std::string doc = docWithEveryBlock("");
  TournamentResults rate = asRun(paperTable1(), "scorpius", "baseline");
  rate.setup.profile = "embedded-paper-goal-rate";
  TournamentResults heldOut = rate;
  for (MatchRecord& m : heldOut.matches) {
    m.seed += 5;
    m.b.goals += 2;  // 2.6 : 2.6
  }
  const TournamentResults main = asRun(paperTable1(), "scorpius", "baseline");
  const auto filled = fillResultsDoc(doc, {main, heldOut, rate});
  ASSERT_TRUE(filled) << filled.error().message;
  const auto block = [&](const std::string& name) {
    const auto from = filled->find("<!-- results:" + name + " -->");
    return filled->substr(from, filled->find("<!-- /results:" + name + " -->") - from);
  };
  EXPECT_NE(block("goal-rate-summary").find("| goals against | 0.60 [-0.08, 1.28] | 0.60 ["),
            std::string::npos)
      << block("goal-rate-summary");
  const std::string seeds = block("goal-rate-seeds");
  const auto first =
      seeds.find("| 1..5 | 5 | 2.60 | 0.60 | 2.00 [1.12, 2.88] | 5 / 0 / 0 | 0.062 |");
  const auto later = seeds.find("| 6..10 | 5 | 2.60 | 2.60 | 0.00 [");
  ASSERT_NE(first, std::string::npos) << seeds;
  ASSERT_NE(later, std::string::npos) << seeds;
  EXPECT_LT(first, later);
}

}  // namespace
}  // namespace scorpius::cli
