#include "monitor/tournament_record.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace scorpius::cli {
namespace {

constexpr const char* kFormat = "scorpius-tournament 1";

Result<std::uint64_t> parseSeed(std::string_view text, std::string_view item) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
    return Error{"--seeds: '" + std::string(item) + "': expected a seed or A..B"};
  }
  return v;
}

Status appendSeedItem(std::string_view item, std::vector<std::uint64_t>& seeds) {
  const auto dots = item.find("..");
  auto first = parseSeed(item.substr(0, dots), item);
  if (!first) return first.error();
  std::uint64_t last = *first;
  if (dots != std::string_view::npos) {
    auto b = parseSeed(item.substr(dots + 2), item);
    if (!b) return b.error();
    last = *b;
    if (last < *first) return Error{"--seeds: '" + std::string(item) + "': range runs backwards"};
  }
  if (!seeds.empty() && *first <= seeds.back()) {
    return Error{"--seeds: '" + std::string(item) + "': seeds must ascend without repeats"};
  }
  if (last - *first > 1000000) return Error{"--seeds: '" + std::string(item) + "': too many"};
  for (std::uint64_t s = *first; s <= last; ++s) seeds.push_back(s);
  return Ok{};
}

nlohmann::json teamJson(const TeamRecord& t) {
  return {{"goals", t.goals},
          {"kicks", t.kicks},
          {"shots", t.shots},
          {"passes", t.passes},
          {"passes_completed", t.passesCompleted},
          {"possession_cycles", t.possessionCycles},
          {"strategy_by_section", t.strategyBySection},
          {"goal_times_s", t.goalTimes_s}};
}

TeamRecord teamFrom(const nlohmann::json& j) {
  TeamRecord t;
  t.goals = j.at("goals").get<int>();
  t.kicks = j.at("kicks").get<int>();
  t.shots = j.at("shots").get<int>();
  t.passes = j.at("passes").get<std::array<int, kPassTypes>>();
  t.passesCompleted = j.at("passes_completed").get<std::array<int, kPassTypes>>();
  t.possessionCycles = j.at("possession_cycles").get<std::uint64_t>();
  t.strategyBySection = j.at("strategy_by_section").get<decltype(t.strategyBySection)>();
  t.goalTimes_s = j.at("goal_times_s").get<std::vector<double>>();
  return t;
}

MatchRecord matchFrom(const nlohmann::json& j) {
  MatchRecord m;
  m.seed = j.at("seed").get<std::uint64_t>();
  m.swapped = j.at("swapped").get<bool>();
  m.gameTime_s = j.at("game_time_s").get<double>();
  m.cycles = j.at("cycles").get<std::uint64_t>();
  m.a = teamFrom(j.at("a"));
  m.b = teamFrom(j.at("b"));
  return m;
}

std::uint64_t decisions(const TeamRecord& t, int strategy) {
  std::uint64_t n = 0;
  for (const auto& section : t.strategyBySection) n += section[static_cast<std::size_t>(strategy)];
  return n;
}

void csvTeam(const TeamRecord& t, std::uint64_t cycles, std::ostream& out) {
  out << ',' << t.goals << ',' << t.shots << ',' << t.kicks;
  for (int i = 0; i < kPassTypes; ++i) {
    out << ',' << t.passes[static_cast<std::size_t>(i)] << ','
        << t.passesCompleted[static_cast<std::size_t>(i)];
  }
  out << ',' << (cycles == 0 ? 0.0 : static_cast<double>(t.possessionCycles) / cycles);
  std::uint64_t all = 0;
  for (int s = 0; s < kStrategies; ++s) all += decisions(t, s);
  for (int s = 0; s < kStrategies; ++s) {
    out << ',' << (all == 0 ? 0.0 : static_cast<double>(decisions(t, s)) / all);
  }
}

}  // namespace

Result<std::vector<std::uint64_t>> parseSeedList(std::string_view text) {
  std::vector<std::uint64_t> seeds;
  while (true) {
    const auto comma = text.find(',');
    if (Status s = appendSeedItem(text.substr(0, comma), seeds); !s) return s.error();
    if (comma == std::string_view::npos) break;
    text = text.substr(comma + 1);
  }
  return seeds;
}

std::string resultsJson(const TournamentResults& results) {
  nlohmann::json matches = nlohmann::json::array();
  for (const MatchRecord& m : results.matches) {
    matches.push_back({{"seed", m.seed},
                       {"swapped", m.swapped},
                       {"game_time_s", m.gameTime_s},
                       {"cycles", m.cycles},
                       {"a", teamJson(m.a)},
                       {"b", teamJson(m.b)}});
  }
  const nlohmann::json j = {{"format", kFormat},
                            {"team_a", results.setup.teamA},
                            {"team_b", results.setup.teamB},
                            {"seconds", results.setup.seconds},
                            {"profile", results.setup.profile},
                            {"matches", matches}};
  return j.dump(1) + "\n";
}

Result<TournamentResults> parseResultsJson(std::string_view text, const std::string& where) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{where + ": not valid JSON"};
  TournamentResults r;
  std::size_t index = 0;
  try {
    if (j.at("format").get<std::string>() != kFormat) {
      return Error{where + ": format is not '" + std::string(kFormat) + "'"};
    }
    r.setup.teamA = j.at("team_a").get<std::string>();
    r.setup.teamB = j.at("team_b").get<std::string>();
    r.setup.seconds = j.at("seconds").get<double>();
    r.setup.profile = j.value("profile", std::string("embedded"));
    for (const nlohmann::json& m : j.at("matches")) {
      ++index;
      r.matches.push_back(matchFrom(m));
    }
  } catch (const nlohmann::json::exception& e) {
    const std::string at = index == 0 ? "" : ": match " + std::to_string(index);
    return Error{where + at + ": " + e.what()};
  }
  return r;
}

std::string resultsCsv(const TournamentResults& results) {
  std::ostringstream out;
  out << "seed,team_a_side";
  for (const char* team : {"a", "b"}) {
    out << ',' << team << "_goals," << team << "_shots," << team << "_kicks";
    for (const char* type : kPassTypeNames) {
      out << ',' << team << "_passes_" << type << ',' << team << "_passes_" << type << "_ok";
    }
    out << ',' << team << "_possession";
    for (const char* s : kStrategyNames) out << ',' << team << "_share_" << s;
  }
  out << '\n';
  out.precision(6);
  for (const MatchRecord& m : results.matches) {
    out << m.seed << ',' << (m.swapped ? "right" : "left");
    csvTeam(m.a, m.cycles, out);
    csvTeam(m.b, m.cycles, out);
    out << '\n';
  }
  return out.str();
}

Result<TournamentResults> mergeResults(const std::vector<TournamentResults>& parts) {
  if (parts.empty()) return Error{"tournament-merge: no result files"};
  TournamentResults merged;
  merged.setup = parts.front().setup;
  for (const TournamentResults& part : parts) {
    const TournamentSetup& s = part.setup;
    if (s.teamA != merged.setup.teamA || s.teamB != merged.setup.teamB ||
        s.seconds != merged.setup.seconds || s.profile != merged.setup.profile) {
      return Error{"tournament-merge: runs differ in teams, seconds or profile (" + s.teamA +
                   " vs " + s.teamB + ", " + std::to_string(s.seconds) + " s, profile " +
                   s.profile + ")"};
    }
    merged.matches.insert(merged.matches.end(), part.matches.begin(), part.matches.end());
  }
  std::sort(merged.matches.begin(), merged.matches.end(),
            [](const MatchRecord& x, const MatchRecord& y) { return x.seed < y.seed; });
  for (std::size_t i = 1; i < merged.matches.size(); ++i) {
    if (merged.matches[i].seed == merged.matches[i - 1].seed) {
      return Error{"tournament-merge: seed " + std::to_string(merged.matches[i].seed) +
                   " is in more than one file"};
    }
  }
  return merged;
}

Result<TournamentResults> readResultsFile(const std::filesystem::path& fileOrRunDir) {
  const std::filesystem::path file =
      std::filesystem::is_directory(fileOrRunDir) ? fileOrRunDir / "matches.json" : fileOrRunDir;
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseResultsJson(text.str(), file.string());
}

}  // namespace scorpius::cli
