// Wire images (protocol/wire_image.h): what the readers get from a message's text, computed
// without the text. Checked bit for bit (the sign of zero included) against the text's reading
// on the real 0.7.3 traffic, on the embedded server's own percepts of a scripted match, on
// random numbers around every rounding tie, and on the forms that must go as text instead.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fixture_lines.h"
#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"
#include "protocol/fixed_number.h"
#include "protocol/sexpr_number.h"
#include "protocol/wire_image.h"
#include "sim/agent_connection.h"
#include "sim/match_server.h"
#include "sim_test_util.h"

namespace scorpius::protocol {
namespace {

// Every field of a percept, doubles as their bits: equal strings = equal bit for bit.
struct Bits {
  std::string s;
  void num(double v) { s += std::to_string(std::bit_cast<std::uint64_t>(v)) + ' '; }
  void num(int v) { s += std::to_string(v) + ' '; }
  void str(const std::string& v) { s += '[' + v + "] "; }
  void pol(const Polar& p) {
    num(p.dist_m);
    num(p.horizontal_deg);
    num(p.vertical_deg);
  }
  void vision(const Vision& v) {
    for (const auto& l : v.landmarks) str(l.name), pol(l.pol);
    s += v.ball ? "ball " : "noball ";
    if (v.ball) pol(*v.ball);
    for (const auto& p : v.players) {
      str(p.team), num(p.id);
      for (const auto& part : p.parts) str(part.name), pol(part.pol);
      s += "/ ";
    }
    for (const auto& l : v.lines) pol(l.a), pol(l.b);
    if (v.myPos_m) num((*v.myPos_m)[0]), num((*v.myPos_m)[1]), num((*v.myPos_m)[2]);
  }
  static std::string of(const Percept& p) {
    Bits b;
    b.num(p.serverTime_s);
    if (const auto& gs = p.gameState) {
      b.s += "GS ";
      b.num(gs->unum.value_or(-12345));
      b.num(static_cast<int>(gs->team)), b.num(gs->scoreLeft), b.num(gs->scoreRight);
      b.num(gs->gameTime_s), b.num(static_cast<int>(gs->playMode));
    }
    for (const auto& h : p.heard) {
      b.str(h.team), b.num(h.gameTime_s), b.num(h.self ? 1 : 0), b.num(h.direction_deg);
      b.str(h.message);
    }
    if (const auto& a = p.agentState) {
      b.s += "AS ";
      b.num(a->pan_deg), b.num(a->tilt_deg), b.num(a->battery), b.num(a->temperature);
    }
    if (p.vision) b.s += "See ", b.vision(*p.vision);
    b.num(p.otherPerceptors);
    return b.s;
  }
};

// What an agent reads from the server's text of p.
std::string viaText(const Percept& p) {
  auto read = parsePercept(writePercept(p));
  EXPECT_TRUE(read.ok()) << (read.ok() ? "" : read.error().message);
  return read.ok() ? Bits::of(read.value()) : "";
}

// The image equals the text's reading; false when p has no image.
bool imageMatchesText(const Percept& p, const std::string& where) {
  Percept image = p;
  if (!toWireImage(image)) return false;
  EXPECT_EQ(Bits::of(image), viaText(p)) << where;
  return true;
}

TEST(WireImage, EveryRealPerceptReadsAsItsText) {
  int checked = 0;
  for (const char* fixture :
       {"rcssserver3d-sphereagent-sample.txt", "rcssserver3d-agent-sample.txt"}) {
    for (const auto& t : sim::testing::readTraffic(fixture)) {
      if (!t.received) continue;
      auto p = parsePercept(t.payload);
      ASSERT_TRUE(p.ok()) << fixture << ":" << t.lineNo;
      const std::string where = std::string(fixture) + ":" + std::to_string(t.lineNo);
      // A Nao's named body parts (head, arms, feet) go as text.
      const bool namedParts = p->vision && !p->vision->players.empty() &&
                              !p->vision->players[0].parts.front().name.empty();
      const bool imaged = imageMatchesText(p.value(), where);
      if (std::string(fixture).find("sphere") != std::string::npos) {
        EXPECT_TRUE(imaged) << where;  // every sphere-agent percept has an image
      }
      if (namedParts) {
        EXPECT_FALSE(imaged) << where;
      }
      checked += imaged ? 1 : 0;
    }
  }
  EXPECT_GE(checked, 150);  // all 150 sphere-agent percepts at least
}

// The embedded server's percepts of 150 cycles: ten agents driving, panning and talking.
TEST(WireImage, TheEmbeddedServersPerceptsReadAsTheirText) {
  const sim::SimParams params = sim::testing::paramsWith("embedded");
  sim::SimState s = sim::makeSimState(params, 5);
  for (int i = 0; i < 10; ++i) {
    const sim::AgentSlot a = sim::addAgent(s);
    (void)sim::step(params, s, std::vector<sim::AgentCommand>{{a, {SceneCommand{"s.rsg", -1}}}});
    (void)sim::step(
        params, s,
        std::vector<sim::AgentCommand>{{a,
                                        {InitCommand{i / 2 + 1, i % 2 ? "Reds" : "Blues"},
                                         BeamCommand{-1.5 - 1.5 * static_cast<double>(i / 2),
                                                     2.0 * static_cast<double>(i / 2) - 4.0, 0}}}});
  }
  std::size_t percepts = 0, seen = 0, heard = 0;
  for (int c = 0; c < 150; ++c) {
    std::vector<sim::AgentCommand> cmds;
    for (sim::AgentSlot a = 0; a < s.agents.size(); ++a) {
      const double phase = 0.07 * c + static_cast<double>(a);
      sim::AgentCommand cmd{a,
                            {DriveCommand{90 * std::cos(phase), 90 * std::sin(phase), 0},
                             PanTiltCommand{5.0 + 2.0 * static_cast<double>(a), 1.0}}};
      if ((c + static_cast<int>(a)) % 13 == 0) {
        cmd.effectors.push_back(SayCommand{"m" + std::to_string(c)});
      }
      cmds.push_back(std::move(cmd));
    }
    for (const sim::AgentPercept& ap : sim::step(params, s, cmds).percepts) {
      ASSERT_TRUE(imageMatchesText(ap.percept, "cycle " + std::to_string(c)));
      ++percepts;
      heard += ap.percept.heard.size();
      seen += ap.percept.vision ? ap.percept.vision->players.size() : 0;
    }
  }
  EXPECT_EQ(percepts, 1500u);
  EXPECT_GT(heard, 0u);
  EXPECT_GT(seen, 0u);
}

// Numbers of every magnitude, and ones at or next to a "%.2f" tie: the image is the text's.
TEST(WireImage, FixedNumbersReadAsTheirText) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 18);
  std::vector<double> values = {
      0.0,   -0.0,   0.004,  -0.004, 0.005,   -0.005,
      0.125, -0.125, 2.675,  1.005,  1e15,    -1e15,
      1e16,  1e300,  -1e300, 5e-324, -5e-324, std::numeric_limits<double>::max()};
  for (int i = 0; i < 60000; ++i) {
    const double v = unit(rng) * std::pow(10.0, exponent(rng));
    values.push_back(v);
    const double tie = (std::round(v * 100.0) + 0.5) / 100.0;  // near a tie of the cents
    values.push_back(tie);
    values.push_back(std::nextafter(tie, 0.0));
  }
  for (double v : values) {
    char text[kFixedMax];
    const std::string_view atom(text, static_cast<std::size_t>(writeFixed(text, v) - text));
    char printed[kFixedMax];
    std::snprintf(printed, sizeof printed, "%.2f", v);
    ASSERT_EQ(atom, printed) << v;
    double read = 0;
    if (!scanShortDouble(atom, read)) read = parseDouble(atom).value();
    double image = 0;
    ASSERT_TRUE(fixedImage(v, image)) << v;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(image), std::bit_cast<std::uint64_t>(read)) << atom;
  }
  double image = 0;
  EXPECT_FALSE(fixedImage(std::numeric_limits<double>::infinity(), image));
  EXPECT_FALSE(fixedImage(std::nan(""), image));
}

Percept sample() {
  Percept p;
  p.serverTime_s = 12.345;
  p.gameState = GameStatePercept{3, Side::Left, 1, 2, 45.678, PlayMode::PlayOn};
  p.heard.push_back({"Blues", 45.6, false, -0.001, "ab1"});
  p.heard.push_back({"", 45.6, true, 17.0, "self_msg"});
  p.agentState = AgentStatePercept{-90, 15, 99.999, 23.005};
  Vision v;
  v.landmarks.push_back({"F1L", {12.344, -0.0049, 3.005}});
  v.ball = Polar{1.125, -2.675, -0.0};
  v.players.push_back({"Reds", 7, {{"", {4.444, 5.555, -6.666}}}});
  v.lines.push_back({{1, 2, 3}, {4, 5, 6}});
  v.myPos_m = std::array<double, 3>{-52.5, 0.0049, 0.2};
  p.vision = v;
  p.otherPerceptors = 0;
  return p;
}

TEST(WireImage, EveryFieldOfAPerceptReadsAsItsText) {
  EXPECT_TRUE(imageMatchesText(sample(), "sample"));
  Percept noTeam = sample();
  noTeam.gameState->unum.reset();  // (GS (team left) ...) without (unum n)
  EXPECT_TRUE(imageMatchesText(noTeam, "no unum"));
  Percept bare;
  bare.vision = Vision{};  // (time (now 0.00))(See)
  EXPECT_TRUE(imageMatchesText(bare, "bare"));
}

// Forms the readers would read otherwise or refuse have no image (and so go as text).
TEST(WireImage, FormsTheTextWouldChangeHaveNoImage) {
  const auto refused = [](auto change) {
    Percept p = sample();
    change(p);
    const std::string before = Bits::of(p);
    Percept image = p;
    const bool has = toWireImage(image);
    EXPECT_EQ(Bits::of(image), before);  // left unchanged
    return !has;
  };
  EXPECT_TRUE(refused([](Percept& p) { p.serverTime_s = std::nan(""); }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->ball->dist_m = INFINITY; }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->landmarks[0].name = "B"; }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->landmarks[0].name = "P"; }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->landmarks[0].name = "F 1"; }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->players[0].team = ""; }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->players[0].parts[0].name = "head"; }));
  EXPECT_TRUE(refused([](Percept& p) { p.vision->players[0].parts.clear(); }));
  EXPECT_TRUE(refused([](Percept& p) { p.heard[0].message = "two words"; }));
  EXPECT_TRUE(refused([](Percept& p) { p.heard[0].team = "a(b"; }));
  EXPECT_TRUE(refused([](Percept& p) { p.gameState->unum = 2'000'000'000; }));
  EXPECT_TRUE(refused([](Percept& p) { p.agentState->pan_deg = -2'000'000'000; }));
  EXPECT_TRUE(refused([](Percept& p) { p.gameState->playMode = static_cast<PlayMode>(250); }));
}

std::string bitsOf(const std::vector<Effector>& cmds) {
  return writeEffectors(cmds) + "|" + [&] {
    std::string s;
    for (const auto& c : cmds) {
      if (const auto* d = std::get_if<DriveCommand>(&c)) {
        for (double v : {d->x, d->y, d->z}) s += std::to_string(std::bit_cast<std::uint64_t>(v));
      }
      if (const auto* k = std::get_if<KickCommand>(&c)) {
        for (double v : {k->elevation_deg, k->power})
          s += std::to_string(std::bit_cast<std::uint64_t>(v));
      }
      s += ',';
    }
    return s;
  }();
}

TEST(WireImage, EffectorsReadAsTheirText) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-9, 9);
  const auto num = [&] { return unit(rng) * std::pow(10.0, exponent(rng)); };
  for (int i = 0; i < 5000; ++i) {
    std::vector<Effector> cmds = {DriveCommand{num(), num(), -0.0},
                                  PanTiltCommand{num(), num()},
                                  KickCommand{num(), num()},
                                  BeamCommand{num(), num(), num()},
                                  SayCommand{"x" + std::to_string(i)},
                                  CatchCommand{},
                                  SynCommand{}};
    std::vector<Effector> image = cmds;
    ASSERT_TRUE(toWireImage(image, 4096));
    auto read = parseEffectors(writeEffectors(cmds));
    ASSERT_TRUE(read.ok());
    ASSERT_EQ(bitsOf(image), bitsOf(read.value())) << writeEffectors(cmds);
  }
}

// Effector numbers of every magnitude, at and next to a six-digit tie and a decade: the image
// is the text's reading.
TEST(WireImage, EffectorNumbersReadAsTheirText) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<double> values = {1.0,      10.0,     1e-4,      1e5,   1e6,    999999.5,
                                9.999995, 1.000005, 0.1234565, 1e300, 5e-324, 123456.5};
  for (int i = 0; i < 40000; ++i) {
    const int e = exponent(rng);
    const double v = unit(rng) * std::pow(10.0, e);
    const double tie = (std::floor(v * std::pow(10.0, 5 - e)) + 0.5) * std::pow(10.0, e - 5);
    for (double x : {v, tie, std::nextafter(tie, 0.0), std::nextafter(tie, INFINITY),
                     std::pow(10.0, e), std::nextafter(std::pow(10.0, e), 0.0)}) {
      values.push_back(i % 2 ? x : -x);
    }
  }
  for (double v : values) {
    std::vector<Effector> cmds = {KickCommand{v, -v}};
    ASSERT_TRUE(toWireImage(cmds, 4096)) << v;
    std::string text;
    appendNumber(text, v);
    const double read = parseDouble(text).value();
    const auto& k = std::get<KickCommand>(cmds[0]);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(k.elevation_deg), std::bit_cast<std::uint64_t>(read))
        << text;
  }
}

TEST(WireImage, EffectorsTheTextWouldChangeHaveNoImage) {
  const auto refused = [](std::vector<Effector> cmds, std::size_t maxBytes = 4096) {
    const std::string before = writeEffectors(cmds);
    const bool has = toWireImage(cmds, maxBytes);
    EXPECT_EQ(writeEffectors(cmds), before);
    return !has;
  };
  EXPECT_TRUE(refused({DriveCommand{1, INFINITY, 0}, SynCommand{}}));
  EXPECT_TRUE(refused({KickCommand{std::nan(""), 1}}));
  EXPECT_TRUE(refused({SayCommand{"two words"}}));
  EXPECT_TRUE(refused({SayCommand{""}}));
  EXPECT_TRUE(refused({InitCommand{1, "Blues"}}));
  EXPECT_TRUE(refused({JointCommand{"he1", 0.5}}));
  EXPECT_TRUE(refused({DriveCommand{1, 2, 3}, SynCommand{}}, 20));  // the text could exceed 20
  EXPECT_FALSE(refused({DriveCommand{1, 2, 3}, SynCommand{}}, 60));
}

// The in-process pair hands a percept across: read as a percept it is the text's reading,
// read as text it is the server's text.
TEST(WireImage, AnInProcessPortReadsAHandedPerceptAsItsText) {
  auto pair = sim::makeInProcessPair(std::make_shared<sim::Doorbell>(), 1, 4096);
  std::string scratch;
  const Percept p = sample();
  ASSERT_TRUE(pair.server->deliverPercept(p, scratch));
  ASSERT_TRUE(pair.server->deliverPercept(p, scratch));
  auto asPercept = pair.agent->receivePercept(std::chrono::milliseconds(0), "test");
  ASSERT_TRUE(asPercept.ok() && asPercept->has_value());
  EXPECT_EQ(Bits::of(**asPercept), viaText(p));
  auto asText = pair.agent->receive(std::chrono::milliseconds(0));
  ASSERT_TRUE(asText.ok() && asText->has_value());
  EXPECT_EQ(**asText, writePercept(p));
  // Recycled storage (a vision kept apart while percepts without one pass) reads the same.
  Percept small = sample();
  small.vision->players.clear();
  Percept noVision = sample();
  noVision.vision.reset();
  noVision.heard.clear();
  for (const Percept* next :
       std::vector<const Percept*>{&small, &noVision, &p, &noVision, &small}) {
    ASSERT_TRUE(pair.server->deliverPercept(*next, scratch));
    auto got = pair.agent->receivePercept(std::chrono::milliseconds(0), "test");
    ASSERT_TRUE(got.ok() && got->has_value());
    EXPECT_EQ(Bits::of(**got), viaText(*next));
    pair.agent->recycle(std::move(**got));
  }
  // A percept without an image goes as its text, and its error is the reader's.
  Percept bad = sample();
  bad.vision->landmarks[0].name = "B";
  ASSERT_TRUE(pair.server->deliverPercept(bad, scratch));
  auto asRead = pair.agent->receivePercept(std::chrono::milliseconds(0), "test");
  auto direct = parsePercept(writePercept(bad), "test");
  ASSERT_EQ(asRead.ok(), direct.ok());
  if (direct.ok()) {
    EXPECT_EQ(Bits::of(**asRead), Bits::of(direct.value()));
  } else {
    EXPECT_EQ(asRead.error().message, direct.error().message);
  }
}

// A server given an agent's commands as messages plays what it plays given their text.
TEST(WireImage, AServerGivenMessagesPlaysWhatItPlaysGivenTheirText) {
  sim::MatchServer typed(sim::defaultSimParams(), 9), text(sim::defaultSimParams(), 9);
  auto a = typed.connectInProcess(), b = text.connectInProcess();
  const auto both = [&](const std::vector<Effector>& cmds) {
    ASSERT_TRUE(a->sendEffectors(cmds).ok());
    ASSERT_TRUE(b->send(writeEffectors(cmds)).ok());
    typed.runCycle();
    text.runCycle();
    ASSERT_EQ(sim::stateHash(typed.state()), sim::stateHash(text.state()));
    auto pa = a->receive(std::chrono::milliseconds(0));
    auto pb = b->receive(std::chrono::milliseconds(0));
    ASSERT_TRUE(pa.ok() && pb.ok());
    ASSERT_EQ(pa->value_or("none"), pb->value_or("none"));
  };
  both({SceneCommand{"rsg/agent/sphere.rsg", -1}, SynCommand{}});
  both({InitCommand{1, "Blues"}, SynCommand{}});
  both({BeamCommand{-3.3333333, 1.23456789, 0}, SynCommand{}});
  for (int c = 0; c < 60; ++c) {
    const double k = 0.1 * c;
    both({DriveCommand{70.123456789 * std::cos(k), 70.987654321 * std::sin(k), 0},
          PanTiltCommand{3.14159265, -0.5}, SayCommand{"c" + std::to_string(c)}, SynCommand{}});
  }
  // Refused as text (counted alike), then the cycle's (syn) on its own.
  ASSERT_TRUE(a->sendEffectors({DriveCommand{1, std::nan(""), 0}}).ok());
  ASSERT_TRUE(
      b->send(writeEffectors(std::vector<Effector>{DriveCommand{1, std::nan(""), 0}})).ok());
  both({SynCommand{}});
  EXPECT_EQ(typed.state().warnings.unknownEffector, text.state().warnings.unknownEffector);
}

}  // namespace
}  // namespace scorpius::protocol
