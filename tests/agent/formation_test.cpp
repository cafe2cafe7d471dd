// Formations load from assets/formations/, stay inside the field, and broken copies fail
// with the file and the key.

#include "agent/strategy/formation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "fuzzy_test_paths.h"

namespace scorpius::agent {
namespace {

std::map<Role, int> roleCounts(const Formation& f) {
  std::map<Role, int> n;
  for (const FormationSlot& s : f.players) ++n[s.role];
  return n;
}

TEST(Formation, TheThreeFormationsHaveTheirRoleCounts) {
  struct Want {
    std::string name;
    int defenders, halfbacks, attackers;
  };
  for (const Want& w : {Want{"4_4_2", 4, 4, 2}, Want{"4_3_3", 4, 3, 3}, Want{"3_5_2", 3, 5, 2}}) {
    Result<Formation> f = loadFormation(test::assetPath("formations/" + w.name + ".json"));
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_EQ(f->name, w.name);
    std::map<Role, int> n = roleCounts(*f);
    EXPECT_EQ(n[Role::Goalie], 1);
    EXPECT_EQ(n[Role::Defender], w.defenders);
    EXPECT_EQ(n[Role::HalfBack], w.halfbacks);
    EXPECT_EQ(n[Role::Attacker], w.attackers);
    EXPECT_EQ(f->slot(1).role, Role::Goalie);
  }
}

TEST(Formation, EveryFileLoadsAndStaysInsideTheField) {
  const FieldGeometry field;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::assetPath("formations"))) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    Result<Formation> f = loadFormation(entry.path().string());
    ASSERT_TRUE(f.ok()) << f.error().message;
    for (std::size_t i = 0; i < 11; ++i) {
      const FormationSlot& s = f->players[i];
      EXPECT_EQ(s.unum, i + 1);
      EXPECT_TRUE(s.area.contains(s.home_m));
      EXPECT_LE(std::abs(s.area.min_m.x()), field.halfLength());
      EXPECT_LE(std::abs(s.area.max_m.y()), field.halfWidth());
    }
  }
  EXPECT_GE(files, 3);
}

struct Broken {
  std::string what;
  std::function<void(nlohmann::json&)> edit;
  std::string expect;  // the whole message after "<file>: "
};

TEST(Formation, BrokenCopiesNameFileAndKey) {
  const std::string good = test::readText(test::assetPath("formations/4_4_2.json"));
  const nlohmann::json base = nlohmann::json::parse(good);
  const std::vector<Broken> cases{
      {"area", [](auto& j) { j["players"][3]["area"]["min"] = {1.0}; },
       "players[3].area.min: expected [x, y] numbers"},
      {"shift", [](auto& j) { j["roles"]["defender"]["strategyShiftX_m"].erase("Attack"); },
       "roles.defender.strategyShiftX_m.Attack: missing"},
      {"role", [](auto& j) { j["players"][5]["role"] = "libero"; },
       "players[5].role: unknown role 'libero' (goalie, defender, halfback, attacker)"},
      {"unum", [](auto& j) { j["players"][4]["unum"] = 4; },
       "players[4].unum: uniform number 4 twice"},
      {"goalie", [](auto& j) { j["players"][0]["role"] = "defender"; },
       "players[0].role: uniform number 1, and only 1, must be the goalie"},
      {"home",
       [](auto& j) {
         j["players"][2]["home"] = {-9.0, 2.0};
       },
       "players[2].home: must be the centre of the area (-10, 2)"},
      {"outside",
       [](auto& j) {
         j["players"][9]["area"]["max"] = {16.0, 8.0};
       },
       "players[9].area.max: outside the 30.000000 x 20.000000 m field"},
      {"count", [](auto& j) { j["players"].erase(10); }, "players: expected 11 players, found 10"},
      {"follow", [](auto& j) { j["roles"]["attacker"]["ballFollowY"] = 1.5; },
       "roles.attacker.ballFollowY: must be in [0, 1]"},
  };
  for (const Broken& b : cases) {
    nlohmann::json j = base;
    b.edit(j);
    const std::string path = test::writeScratch("broken_" + b.what + ".json", j.dump(2));
    Result<Formation> f = loadFormation(path);
    ASSERT_FALSE(f.ok()) << b.what;
    EXPECT_EQ(f.error().message, path + ": " + b.expect);
  }
}

TEST(Formation, SyntaxErrorGivesLineAndColumn) {
  const std::string path = test::writeScratch("truncated.json", "{\n  \"name\": \"4_4_2\",\n  [");
  Result<Formation> f = loadFormation(path);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().message.rfind(path + ": ", 0), 0U);
  EXPECT_NE(f.error().message.find("line 3"), std::string::npos) << f.error().message;
  EXPECT_EQ(f.error().message.find('\n'), std::string::npos);
  EXPECT_EQ(loadFormation("/nonexistent.json").error().message,
            "/nonexistent.json: cannot open file");
}

}  // namespace
}  // namespace scorpius::agent
