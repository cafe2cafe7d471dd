#include "monitor/tournament_report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "monitor/tournament_summary.h"

namespace scorpius::cli {
namespace {

constexpr std::size_t kTableRows = 10;  // per-match rows shown; the rest are in matches.csv

std::string fixed(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string pValue(double p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, p < 0.001 ? "%.2g" : "%.3f", p);
  return buf;
}

std::string ciText(const stats::MeanInterval& ci) {
  return "[" + fixed(ci.low()) + ", " + fixed(ci.high()) + "]";
}

std::string meanCi(const stats::MeanInterval& ci) {
  return fixed(ci.mean) + " " + ciText(ci);
}

constexpr const char* kMainProfile = "embedded";  // the tables without a profile in their name
constexpr const char* kKeeperProfile = "embedded-paper-keeper";       // the keeper study
constexpr const char* kGoalRateProfile = "embedded-paper-goal-rate";  // the paper's goal rate
// The catch-margin sweep's profiles are named by their margin: embedded-margin-0.2.
constexpr std::string_view kSweepPrefix = "embedded-margin-";

std::uint64_t firstSeed(const TournamentResults& r) {
  return r.matches.empty() ? 0 : r.matches.front().seed;
}

// Every run of a against b on a profile, by first seed.
std::vector<const TournamentResults*> runsOf(const std::vector<TournamentResults>& runs,
                                             const std::string& a, const std::string& b,
                                             const std::string& profile) {
  std::vector<const TournamentResults*> found;
  for (const TournamentResults& r : runs) {
    if (r.setup.teamA == a && r.setup.teamB == b && r.setup.profile == profile) {
      found.push_back(&r);
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto* x, const auto* y) { return firstSeed(*x) < firstSeed(*y); });
  return found;
}

// The run of a against b on a profile. A second run of the same teams on later seeds is a
// held-out check (the goal-rate-seeds block); the main run is the one from the lowest seed.
const TournamentResults* findRun(const std::vector<TournamentResults>& runs, const std::string& a,
                                 const std::string& b, const std::string& profile = kMainProfile) {
  const std::vector<const TournamentResults*> found = runsOf(runs, a, b, profile);
  return found.empty() ? nullptr : found.front();
}

std::string setupBlock(const TournamentResults& main) {
  std::ostringstream out;
  out << "Numbers below: **" << main.matches.size() << " matches** of "
      << fixed(main.setup.seconds, 0) << " s game time each, seeds " << main.matches.front().seed
      << ".." << main.matches.back().seed << " (team A on the right for even seeds).\n";
  return out.str();
}

std::string table1Block(const TournamentResults& main) {
  const TournamentResults paper = paperTable1();
  const TournamentSummary p = summarize(paper);
  const TournamentSummary s = summarize(main);
  std::ostringstream out;
  out << "| Match | Paper: goals A | Paper: goals B | Ours: seed (A's side) | Ours: goals A | "
         "Ours: goals B |\n|---|---|---|---|---|---|\n";
  const std::size_t rows =
      std::max(paper.matches.size(), std::min(main.matches.size(), kTableRows));
  for (std::size_t i = 0; i < rows; ++i) {
    out << "| " << i + 1 << " | ";
    if (i < paper.matches.size()) {
      out << paper.matches[i].a.goals << " | " << paper.matches[i].b.goals << " | ";
    } else {
      out << " |  | ";
    }
    if (i < main.matches.size()) {
      const MatchRecord& m = main.matches[i];
      out << m.seed << " (" << (m.swapped ? "right" : "left") << ") | " << m.a.goals << " | "
          << m.b.goals << " |\n";
    } else {
      out << " |  |  |\n";
    }
  }
  if (main.matches.size() > rows) {
    out << "| ... |  |  | " << main.matches.size() - rows << " more in matches.csv |  |  |\n";
  }
  out << "| Average | " << fixed(p.goalsFor.mean, 1) << " | " << fixed(p.goalsAgainst.mean, 1)
      << " | " << s.matches << " matches | " << fixed(s.goalsFor.mean) << " | "
      << fixed(s.goalsAgainst.mean) << " |\n";
  out << "| 95% CI | " << ciText(p.goalsFor) << " | " << ciText(p.goalsAgainst) << " |  | "
      << ciText(s.goalsFor) << " | " << ciText(s.goalsAgainst) << " |\n";
  return out.str();
}

std::string summaryBlock(const TournamentResults& main) {
  const TournamentSummary p = summarize(paperTable1());
  const TournamentSummary s = summarize(main);
  auto wdl = [](const TournamentSummary& x) {
    return std::to_string(x.wins) + " / " + std::to_string(x.draws) + " / " +
           std::to_string(x.losses);
  };
  std::ostringstream out;
  out << "| Team A against team B | Paper (" << p.matches << " matches) | Ours (" << s.matches
      << " matches) |\n|---|---|---|\n";
  out << "| goals for, mean [95% CI] | " << meanCi(p.goalsFor) << " | " << meanCi(s.goalsFor)
      << " |\n";
  out << "| goals against | " << meanCi(p.goalsAgainst) << " | " << meanCi(s.goalsAgainst)
      << " |\n";
  out << "| goal difference | " << meanCi(p.goalDifference) << " | " << meanCi(s.goalDifference)
      << " |\n";
  out << "| won / drawn / lost | " << wdl(p) << " | " << wdl(s) << " |\n";
  out << "| t-test of the difference: t (dof), p | " << fixed(p.tTest.t) << " (" << p.tTest.dof
      << "), " << pValue(p.tTest.pTwoSided) << " | " << fixed(s.tTest.t) << " (" << s.tTest.dof
      << "), " << pValue(s.tTest.pTwoSided) << " |\n";
  out << "| Wilcoxon signed-rank: W+ / W-, exact p | " << fixed(p.wilcoxon.wPlus, 1) << " / "
      << fixed(p.wilcoxon.wMinus, 1) << ", " << pValue(p.wilcoxon.pTwoSided) << " | "
      << fixed(s.wilcoxon.wPlus, 1) << " / " << fixed(s.wilcoxon.wMinus, 1) << ", "
      << pValue(s.wilcoxon.pTwoSided) << " |\n";
  return out.str();
}

std::string passesBlock(const TournamentResults& main) {
  const TournamentSummary s = summarize(main);
  std::ostringstream out;
  out << "| Team | secure: ok / kicked (rate) | normal | risky | shots per match | possession |\n"
         "|---|---|---|---|---|---|\n";
  for (const auto& [name, t] : {std::pair{main.setup.teamA, s.a}, {main.setup.teamB, s.b}}) {
    out << "| " << name;
    for (std::size_t i = 0; i < kPassTypes; ++i) {
      const double rate = t.passes[i] == 0 ? 0.0 : 100.0 * t.passesCompleted[i] / t.passes[i];
      out << " | " << t.passesCompleted[i] << " / " << t.passes[i] << " (" << fixed(rate, 0)
          << "%)";
    }
    out << " | " << fixed(t.meanShots, 1) << " | " << fixed(100.0 * t.meanPossession, 0) << "% |\n";
  }
  return out.str();
}

std::string strategyBlock(const TournamentResults& main) {
  const TeamSummary a = summarize(main).a;
  std::ostringstream out;
  out << "| Ball section (A's own goal line = 1) | share of decisions";
  for (const char* name : kStrategyNames) out << " | " << name;
  out << " |\n|---|---|---|---|---|---|\n";
  for (std::size_t sec = 0; sec < kBallSections; ++sec) {
    out << "| " << sec + 1 << " | " << fixed(100.0 * a.sectionShare[sec], 0) << "%";
    for (double share : a.strategyShareBySection[sec])
      out << " | " << fixed(100.0 * share, 0) << "%";
    out << " |\n";
  }
  out << "| all | 100%";
  for (double share : a.strategyShare) out << " | " << fixed(100.0 * share, 0) << "%";
  out << " |\n";
  return out.str();
}

std::string ablationCells(const TournamentResults* run) {
  if (run == nullptr) return " not run |  |  |  |";
  const TournamentSummary s = summarize(*run);
  return " " + fixed(s.goalsFor.mean) + " | " + fixed(s.goalsAgainst.mean) + " | " +
         meanCi(s.goalDifference) + " | " + pValue(s.wilcoxon.pTwoSided) + " |";
}

std::string ablationBlock(const std::vector<TournamentResults>& runs,
                          const std::string& profile = kMainProfile) {
  std::vector<std::string> variants;
  for (const TournamentResults& r : runs) {
    const std::string& a = r.setup.teamA;
    if (r.setup.profile == profile && a.find(':') != std::string::npos &&
        std::find(variants.begin(), variants.end(), a) == variants.end()) {
      variants.push_back(a);
    }
  }
  std::ostringstream out;
  out << "| Team A | vs baseline: GF | GA | difference [95% CI] | Wilcoxon p | vs full team: GF | "
         "GA | difference [95% CI] | Wilcoxon p |\n|---|---|---|---|---|---|---|---|---|\n";
  out << "| scorpius (full) |" << ablationCells(findRun(runs, "scorpius", "baseline", profile))
      << " - | - | - | - |\n";
  for (const std::string& v : variants) {
    out << "| " << v << " |" << ablationCells(findRun(runs, v, "baseline", profile))
        << ablationCells(findRun(runs, v, "scorpius", profile)) << "\n";
  }
  return out.str();
}

// Against the baseline on the keeper study's profile (the full team and its ablations), after
// the full team's main run: how much of the result the goalie decides.
std::string keeperBlock(const std::vector<TournamentResults>& runs) {
  std::vector<const TournamentResults*> rows;
  if (const TournamentResults* main = findRun(runs, "scorpius", "baseline")) rows.push_back(main);
  for (const TournamentResults& r : runs) {
    if (r.setup.profile == kKeeperProfile && r.setup.teamB == "baseline") rows.push_back(&r);
  }
  std::ostringstream out;
  out << "| Team A | server profile | matches | GF | GA | difference [95% CI] | "
         "won / drawn / lost | Wilcoxon p | shots per match (A / B) |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
  for (const TournamentResults* r : rows) {
    const TournamentSummary s = summarize(*r);
    out << "| " << r->setup.teamA << " | " << r->setup.profile << " | " << s.matches << " | "
        << fixed(s.goalsFor.mean) << " | " << fixed(s.goalsAgainst.mean) << " | "
        << meanCi(s.goalDifference) << " | " << s.wins << " / " << s.draws << " / " << s.losses
        << " | " << pValue(s.wilcoxon.pTwoSided) << " | " << fixed(s.a.meanShots, 1) << " / "
        << fixed(s.b.meanShots, 1) << " |\n";
  }
  return out.str();
}

// The catch-margin sweep, by margin. The total goals a match has its own column: it alone
// chose the goal-rate profile's margin (the paper's 3.2), not the difference.
std::string sweepBlock(const std::vector<TournamentResults>& runs) {
  std::vector<std::pair<double, const TournamentResults*>> rows;
  for (const TournamentResults& r : runs) {
    if (const auto m = sweepMargin(r.setup.profile);
        m && r.setup.teamA == "scorpius" && r.setup.teamB == "baseline") {
      rows.emplace_back(*m, &r);
    }
  }
  std::sort(rows.begin(), rows.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  std::ostringstream out;
  out << "| catch margin (m) | matches | goals per match (A + B) | GF | GA | "
         "difference [95% CI] | won / drawn / lost | shots per match (A / B) |\n"
         "|---|---|---|---|---|---|---|---|\n";
  if (rows.empty()) out << "| not run |  |  |  |  |  |  |  |\n";
  for (const auto& [margin, r] : rows) {
    const TournamentSummary s = summarize(*r);
    out << "| " << fixed(margin, 3) << " | " << s.matches << " | "
        << fixed(s.goalsFor.mean + s.goalsAgainst.mean) << " | " << fixed(s.goalsFor.mean) << " | "
        << fixed(s.goalsAgainst.mean) << " | " << meanCi(s.goalDifference) << " | " << s.wins
        << " / " << s.draws << " / " << s.losses << " | " << fixed(s.a.meanShots, 1) << " / "
        << fixed(s.b.meanShots, 1) << " |\n";
  }
  return out.str();
}

// A block of the goal-rate profile's main run, or a line saying it was not run.
std::string goalRateBlock(const std::vector<TournamentResults>& runs,
                          const std::function<std::string(const TournamentResults&)>& block) {
  const TournamentResults* run = findRun(runs, "scorpius", "baseline", kGoalRateProfile);
  if (run == nullptr || run->matches.empty()) {
    return std::string("Not run: no scorpius-vs-baseline run on profile ") + kGoalRateProfile +
           ".\n";
  }
  return block(*run);
}

// Every run of the full team against the baseline at the paper's goal rate, by first seed: the
// main run, on whose seeds the profile's margin (1..20) and the team's variants (1..100) were
// chosen, and the held-out runs on seeds that chose nothing.
std::string goalRateSeedsBlock(const std::vector<TournamentResults>& runs) {
  std::ostringstream out;
  out << "| seeds | matches | GF | GA | difference [95% CI] | won / drawn / lost | Wilcoxon p |\n"
         "|---|---|---|---|---|---|---|\n";
  const auto rows = runsOf(runs, "scorpius", "baseline", kGoalRateProfile);
  if (rows.empty()) out << "| not run |  |  |  |  |  |  |\n";
  for (const TournamentResults* r : rows) {
    const TournamentSummary s = summarize(*r);
    const auto [lo, hi] = std::minmax_element(
        r->matches.begin(), r->matches.end(),
        [](const MatchRecord& x, const MatchRecord& y) { return x.seed < y.seed; });
    out << "| "
        << (r->matches.empty() ? std::string("-")
                               : std::to_string(lo->seed) + ".." + std::to_string(hi->seed))
        << " | " << s.matches << " | " << fixed(s.goalsFor.mean) << " | "
        << fixed(s.goalsAgainst.mean) << " | " << meanCi(s.goalDifference) << " | " << s.wins
        << " / " << s.draws << " / " << s.losses << " | " << pValue(s.wilcoxon.pTwoSided) << " |\n";
  }
  return out.str();
}

// Replaces the body of block `name`; the markers stay so the doc can be regenerated.
Status replaceBlock(std::string& doc, const std::string& name, const std::string& body) {
  const std::string open = "<!-- results:" + name + " -->";
  const std::string close = "<!-- /results:" + name + " -->";
  const auto begin = doc.find(open);
  const auto end = doc.find(close);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    return Error{"results doc: missing block '" + open + "' ... '" + close + "'"};
  }
  const auto from = begin + open.size();
  doc.replace(from, end - from, "\n" + body);
  return Ok{};
}

}  // namespace

TournamentResults paperTable1() {
  constexpr std::array<std::array<int, 2>, 5> kGoals = {{{2, 0}, {3, 0}, {3, 1}, {3, 1}, {2, 1}}};
  TournamentResults r;
  r.setup = {"paper team A", "paper team B", 600.0};
  std::uint64_t match = 0;
  for (const auto& g : kGoals) {
    MatchRecord m;
    m.seed = ++match;
    m.a.goals = g[0];
    m.b.goals = g[1];
    r.matches.push_back(m);
  }
  return r;
}

std::optional<double> sweepMargin(const std::string& profile) {
  if (profile.rfind(kSweepPrefix, 0) != 0) return std::nullopt;
  const std::string number = profile.substr(kSweepPrefix.size());
  char* end = nullptr;
  const double m = std::strtod(number.c_str(), &end);
  if (number.empty() || end != number.c_str() + number.size()) return std::nullopt;
  return m;
}

Result<std::string> goalMatchArgs(const TournamentResults& main) {
  for (bool teamA : {true, false}) {
    for (const MatchRecord& m : main.matches) {
      const TeamRecord& scorer = teamA ? m.a : m.b;
      if (scorer.goalTimes_s.empty()) continue;
      const double t = scorer.goalTimes_s.front();
      const std::string& left = m.swapped ? main.setup.teamB : main.setup.teamA;
      const std::string& right = m.swapped ? main.setup.teamA : main.setup.teamB;
      std::string args = "--seed " + std::to_string(m.seed);
      args.append(" --left ").append(left).append(" --right ").append(right);
      return args.append(" --at ").append(fixed(t, 2));
    }
  }
  return Error{"tournament-report: no goal in " + std::to_string(main.matches.size()) + " matches"};
}

Result<std::string> fillResultsDoc(std::string_view doc,
                                   const std::vector<TournamentResults>& runs) {
  const TournamentResults* main = findRun(runs, "scorpius", "baseline");
  if (main == nullptr || main->matches.empty()) {
    return Error{"tournament-report: no run of scorpius (team A) against baseline (team B)"};
  }
  std::string out(doc);
  const std::vector<std::pair<std::string, std::function<std::string()>>> blocks = {
      {"setup", [&] { return setupBlock(*main); }},
      {"table1", [&] { return table1Block(*main); }},
      {"summary", [&] { return summaryBlock(*main); }},
      {"passes", [&] { return passesBlock(*main); }},
      {"strategy", [&] { return strategyBlock(*main); }},
      {"ablation", [&] { return ablationBlock(runs); }},
      {"keeper", [&] { return keeperBlock(runs); }},
      {"sweep", [&] { return sweepBlock(runs); }},
      {"goal-rate-table1", [&] { return goalRateBlock(runs, table1Block); }},
      {"goal-rate-summary", [&] { return goalRateBlock(runs, summaryBlock); }},
      {"goal-rate-ablation", [&] { return ablationBlock(runs, kGoalRateProfile); }},
      {"goal-rate-seeds", [&] { return goalRateSeedsBlock(runs); }}};
  for (const auto& [name, body] : blocks) {
    if (Status s = replaceBlock(out, name, body()); !s) return s.error();
  }
  return out;
}

}  // namespace scorpius::cli
