// The command-line team syntax for ablations.

#include <gtest/gtest.h>

#include "monitor/team_spec.h"

namespace scorpius::cli {
namespace {

TEST(TeamSpec, SwitchesOffTheNamedPartsOnly) {
  auto t = parseTeamSpec("scorpius:-strategy,-say", SCORPIUS_ASSET_DIR);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->kind, agent::TeamKind::Scorpius);
  EXPECT_FALSE(t->switches.strategy);
  EXPECT_FALSE(t->switches.say);
  EXPECT_TRUE(t->switches.passType);
  EXPECT_TRUE(t->switches.dribble);
  EXPECT_TRUE(t->switches.marking);
  EXPECT_NE(t->name, "Scorpius");  // the variant is told apart in results
}

TEST(TeamSpec, PlainNamesGiveTheTwoTeams) {
  auto full = parseTeamSpec("scorpius", SCORPIUS_ASSET_DIR);
  auto base = parseTeamSpec("baseline", SCORPIUS_ASSET_DIR);
  ASSERT_TRUE(full && base);
  EXPECT_TRUE(full->switches.strategy && full->switches.marking && full->switches.say);
  EXPECT_FALSE(base->switches.strategy || base->switches.marking || base->switches.say);
}

TEST(TeamSpec, BadSpecsNameWhatIsWrong) {
  EXPECT_FALSE(parseTeamSpec("nobody", SCORPIUS_ASSET_DIR));
  auto unknown = parseTeamSpec("scorpius:-foo", SCORPIUS_ASSET_DIR);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("foo"), std::string::npos);
  EXPECT_FALSE(parseTeamSpec("scorpius:strategy", SCORPIUS_ASSET_DIR));
  EXPECT_FALSE(parseTeamSpec("scorpius:-", SCORPIUS_ASSET_DIR));
}

}  // namespace
}  // namespace scorpius::cli
