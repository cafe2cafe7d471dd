#include "protocol/monitor_predicates.h"

#include <cmath>

#include "protocol/sexpr_number.h"
#include "soccer/play_mode.h"

namespace scorpius::protocol {
namespace {

using Token = SExprReader::Token;

class PredicateReader {
 public:
  PredicateReader(SExprReader& r, std::uint64_t message, MonitorState& s)
      : r_(r), message_(message), s_(s) {}

  bool run() {
    if (r_.next() != Token::Open) return fail("expected '(' to start the predicate list");
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      if (t != Token::Open || r_.next() != Token::Atom) return fail("expected '(<predicate>'");
      if (!readOne(r_.atom())) return false;
    }
    return true;
  }

 private:
  bool fail(std::string what) {
    if (r_.problem().empty()) r_.fail(std::move(what));
    return false;
  }

  bool number(std::string_view name, double& out) {
    if (r_.next() != Token::Atom) return fail("expected a number in " + std::string(name));
    const auto v = parseDouble(r_.atom());
    if (!v || !std::isfinite(*v)) {
      return fail("expected a finite number in " + std::string(name) + ", found '" +
                  std::string(r_.atom()) + "'");
    }
    out = *v;
    return true;
  }

  bool integer(std::string_view name, int& out) {
    double v = 0;
    if (!number(name, v)) return false;
    if (v != std::floor(v) || std::fabs(v) > 1e9)
      return fail("expected an integer in " + std::string(name));
    out = static_cast<int>(v);
    return true;
  }

  bool atom(std::string_view name, std::string& out) {
    if (r_.next() != Token::Atom) return fail("expected a name in " + std::string(name));
    out.assign(r_.atom());
    return true;
  }

  bool close(std::string_view name) {
    return r_.next() == Token::Close || fail("expected ')' after " + std::string(name));
  }

  bool readOne(std::string_view name) {
    if (name == "time") return number(name, s_.game.time_s) && close(name);
    if (name == "half") return integer(name, s_.game.half) && close(name);
    if (name == "score_left") return integer(name, s_.game.scoreLeft) && close(name);
    if (name == "score_right") return integer(name, s_.game.scoreRight) && close(name);
    if (name == "play_mode") return readPlayMode();
    if (name == "team_left") return atom(name, s_.game.teamLeft) && close(name);
    if (name == "team_right") return atom(name, s_.game.teamRight) && close(name);
    if (name == "play_modes") return readPlayModeNames();
    if (name == "foul") return readFoul();
    if (name == "pass_mode_score_wait_left")
      return number(name, s_.passModeScoreWaitLeft_s) && close(name);
    if (name == "pass_mode_score_wait_right")
      return number(name, s_.passModeScoreWaitRight_s) && close(name);
    for (const EnvironmentPredicate& p : kEnvironmentPredicates) {
      if (p.name != name) continue;
      double v = 0;
      if (!number(name, v) || !close(name)) return false;
      if (p.field != nullptr) s_.field.*p.field = v;
      if (p.rule != nullptr) s_.rules.*p.rule = v;
      if (p.field == &FieldGeometry::freeKickDistance_m) s_.field.centreCircleRadius_m = v;
      s_.environmentSeen = true;
      return true;
    }
    ++s_.unknownPredicates;
    return r_.skipToDepth(r_.depth() - 1);
  }

  // play_mode is an index into the play_modes list of the last full state; without a list it
  // is read against the 0.7.3 table (section 6.1).
  bool readPlayMode() {
    int index = 0;
    if (!integer("play_mode", index)) return false;
    std::optional<PlayMode> mode;
    if (index >= 0 && static_cast<std::size_t>(index) < s_.playModeNames.size()) {
      mode = playModeFromName(s_.playModeNames[static_cast<std::size_t>(index)]);
    } else if (s_.playModeNames.empty()) {
      mode = playModeFromIndex(index);
    }
    if (!mode) return fail("play_mode " + std::to_string(index) + " names no known play mode");
    s_.game.playMode = *mode;
    return close("play_mode");
  }

  bool readPlayModeNames() {
    s_.playModeNames.clear();
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      if (t != Token::Atom) return fail("expected play mode names in play_modes");
      s_.playModeNames.emplace_back(r_.atom());
    }
    return true;
  }

  bool readFoul() {
    FoulEvent f;
    int team = 0;
    if (!integer("foul", f.index) || !integer("foul", f.type) || !integer("foul", team) ||
        !integer("foul", f.unum) || !close("foul")) {
      return false;
    }
    f.side = team == 1 ? Side::Left : (team == 2 ? Side::Right : Side::Unknown);
    f.message = message_;
    s_.lastFoul = f;
    return true;
  }

  SExprReader& r_;
  std::uint64_t message_;
  MonitorState& s_;
};

}  // namespace

Status readPredicates(SExprReader& r, std::string_view source, std::uint64_t message,
                      MonitorState& state) {
  PredicateReader reader(r, message, state);
  if (!reader.run()) return r.error(source);
  return Ok{};
}

}  // namespace scorpius::protocol
