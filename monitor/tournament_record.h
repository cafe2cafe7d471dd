#pragma once
// What a tournament keeps of each match: raw counts per TEAM (not per side), so that results
// from several runs merge exactly and every summary is recomputed from the same integers.
// Team A is the one given as --left (normally scorpius), team B the one given as --right; in
// side-swapped matches team A plays on the right.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "soccer/result.h"

namespace scorpius::cli {

// The ball's position along the field, from the team's own goal line to the opponent's.
inline constexpr int kBallSections = 5;
inline constexpr int kStrategies = 4;  // Danger, Careful, Attack, GoodToGoal
inline constexpr int kPassTypes = 3;   // Secure, Normal, Risky
inline constexpr std::array<const char*, kStrategies> kStrategyNames = {"Danger", "Careful",
                                                                        "Attack", "GoodToGoal"};
inline constexpr std::array<const char*, kPassTypes> kPassTypeNames = {"secure", "normal", "risky"};

struct TeamRecord {
  int goals = 0;
  int kicks = 0;
  int shots = 0;
  std::array<int, kPassTypes> passes{};
  std::array<int, kPassTypes> passesCompleted{};
  std::uint64_t possessionCycles = 0;
  // Player decisions under each strategy, by the ball's section in this team's attacking frame.
  std::array<std::array<std::uint64_t, kStrategies>, kBallSections> strategyBySection{};
  std::vector<double> goalTimes_s;  // game time of each goal this team scored
};

struct MatchRecord {
  std::uint64_t seed = 0;
  bool swapped = false;  // team A played on the right
  double gameTime_s = 0.0;
  std::uint64_t cycles = 0;
  TeamRecord a;
  TeamRecord b;
};

struct TournamentSetup {
  std::string teamA = "scorpius";
  std::string teamB = "baseline";
  double seconds = 600.0;  // game seconds per match
  // The server profile's name (assets/profiles/*.json "name"); files from before the key
  // existed were all played on the embedded one.
  std::string profile = "embedded";
};

struct TournamentResults {
  TournamentSetup setup;
  std::vector<MatchRecord> matches;  // in seed order
};

// Side swapping by seed parity, so a tournament split by seed range swaps the same matches.
[[nodiscard]] constexpr bool swappedForSeed(std::uint64_t seed) {
  return seed % 2 == 0;
}

// "1..100", "3,5,9" or "1..10,20": ascending and without repeats; errors name the item.
Result<std::vector<std::uint64_t>> parseSeedList(std::string_view text);

// matches.json: the setup and every record, exactly (doubles round-trip).
std::string resultsJson(const TournamentResults& results);
// `where` names the input in errors ("run1/matches.json: match 3: missing key 'seed'").
Result<TournamentResults> parseResultsJson(std::string_view text, const std::string& where);
// A matches.json file, or a run folder holding one; errors name the file.
Result<TournamentResults> readResultsFile(const std::filesystem::path& fileOrRunDir);
// One row per match: seeds, sides, score, shots, passes by type, possession, strategy shares.
std::string resultsCsv(const TournamentResults& results);

// Combines runs of the same setup; errors on a different setup or a seed played twice.
Result<TournamentResults> mergeResults(const std::vector<TournamentResults>& parts);

}  // namespace scorpius::cli
