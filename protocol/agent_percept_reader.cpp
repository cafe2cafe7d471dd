// parsePercept: the agent-side reader of perceptor messages (agent_perceptors.h).

#include <cmath>
#include <iterator>

#include "protocol/agent_perceptors.h"
#include "protocol/sexpr.h"

namespace scorpius::protocol {
namespace {

// Wire integers larger than this are not numbers any server sends; an int holds them all.
constexpr double kMaxWholeNumber = 1e9;

class PerceptReader {
 public:
  explicit PerceptReader(std::string_view source) : source_(source) {}

  Status fail(SExpr at, const std::string& what) {
    if (!error_) error_ = makeError(source_, at.valid() ? at.offset() : 0, what);
    return *error_;
  }
  [[nodiscard]] bool failed() const { return error_.has_value(); }
  Status status() const { return error_ ? Status(*error_) : Status(Ok{}); }

  double number(SExpr e, std::size_t i) {
    const auto v = e.number(i);
    if (v && std::isfinite(*v)) return *v;
    fail(e.child(i).valid() ? e.child(i) : e,
         "(" + std::string(e.head()) + " ...): argument " + std::to_string(i) + " is not a number");
    return 0.0;
  }

  // A number stored as an int (numbers, scores, the pan/tilt the server rounds): checked
  // before the conversion, which is undefined behaviour for values an int cannot hold.
  int whole(SExpr e, std::size_t i, bool roundIt) {
    const double v = number(e, i);
    const double w = roundIt ? std::round(v) : std::trunc(v);
    if (std::abs(w) > kMaxWholeNumber) {
      fail(e.child(i).valid() ? e.child(i) : e, "(" + std::string(e.head()) + " ...): argument " +
                                                    std::to_string(i) + " is out of range");
      return 0;
    }
    return static_cast<int>(w);
  }
  int wholeField(SExpr e, std::string_view name) {
    const SExpr f = e.find(name);
    if (!f.valid() || f.size() != 2) {
      field(e, name);  // reports the missing value
      return 0;
    }
    return whole(f, 1, false);
  }

  Polar polar(SExpr e) {  // e = (pol d h v)
    if (e.head() != "pol" || e.size() != 4) {
      fail(e, "expected (pol distance horizontal vertical)");
      return {};
    }
    return {number(e, 1), number(e, 2), number(e, 3)};
  }

  // The value of a one-argument sub-list (name v) of e, e.g. (now 5.2) inside (time ...).
  double field(SExpr e, std::string_view name) {
    const SExpr f = e.find(name);
    if (!f.valid() || f.size() != 2) {
      fail(e, "(" + std::string(e.head()) + " ...): missing (" + std::string(name) + " value)");
      return 0.0;
    }
    return number(f, 1);
  }

  GameStatePercept gameState(SExpr e) {
    GameStatePercept gs;
    if (const SExpr u = e.find("unum"); u.valid()) gs.unum = whole(u, 1, false);
    if (const SExpr t = e.find("team"); t.valid()) {
      const std::string_view side = t.child(1).atom();
      gs.team = side == "left" ? Side::Left : (side == "right" ? Side::Right : Side::Unknown);
      if (gs.team == Side::Unknown) fail(t, "(GS (team ...)): expected left or right");
    }
    if (e.find("sl").valid()) gs.scoreLeft = wholeField(e, "sl");
    if (e.find("sr").valid()) gs.scoreRight = wholeField(e, "sr");
    gs.gameTime_s = field(e, "t");
    const SExpr pm = e.find("pm");
    const auto mode = pm.valid() ? playModeFromName(pm.child(1).atom()) : std::nullopt;
    if (!mode) {
      fail(pm.valid() ? pm : e, "(GS (pm ...)): unknown play mode");
    } else {
      gs.playMode = *mode;
    }
    return gs;
  }

  HeardMessage hear(SExpr e) {
    HeardMessage h;
    // (hear team time self|dir msg) with LabelMessages; older servers omit the team.
    std::size_t i = 1;
    if (e.size() == 5) h.team = std::string(e.child(i++).atom());
    if (e.size() != 4 && e.size() != 5) {
      fail(e, "(hear ...): expected (hear [team] time self|direction message)");
      return h;
    }
    h.gameTime_s = number(e, i++);
    if (e.child(i).atom() == "self") {
      h.self = true;
    } else {
      h.direction_deg = number(e, i);
    }
    h.message = std::string(e.child(i + 1).atom());
    return h;
  }

  AgentStatePercept agentState(SExpr e) {
    AgentStatePercept a;
    const SExpr pt = e.find("pan_tilt");
    if (pt.valid() && pt.size() == 3) {
      a.pan_deg = whole(pt, 1, true);
      a.tilt_deg = whole(pt, 2, true);
    }
    if (e.find("battery").valid()) a.battery = field(e, "battery");
    if (e.find("temp").valid()) a.temperature = field(e, "temp");
    return a;
  }

  SeenPlayer player(SExpr e) {
    SeenPlayer p;
    // Children by iterator: child(i) walks from the first child, so indexing would be
    // quadratic in the entries of a (See ...) with 30 of them.
    for (auto it = std::next(e.begin()); it != e.end() && !failed(); ++it) {
      const SExpr part = *it;
      if (part.head() == "team") {
        p.team = std::string(part.child(1).atom());
      } else if (part.head() == "id") {
        p.id = whole(part, 1, false);
      } else if (part.head() == "pol") {
        p.parts.push_back({"", polar(part)});
      } else if (part.size() == 2) {
        p.parts.push_back({std::string(part.head()), polar(part.child(1))});
      } else {
        fail(part, "(P ...): expected (team X), (id n), (pol ...) or (part (pol ...))");
      }
    }
    return p;
  }

  Vision vision(SExpr e) {
    Vision v;
    for (auto it = std::next(e.begin()); it != e.end() && !failed(); ++it) {
      const SExpr obj = *it;
      const std::string_view name = obj.head();
      if (name == "P") {
        v.players.push_back(player(obj));
      } else if (name == "L" && obj.size() == 3) {
        v.lines.push_back({polar(obj.child(1)), polar(obj.child(2))});
      } else if (name == "mypos" && obj.size() == 4) {
        v.myPos_m = std::array<double, 3>{number(obj, 1), number(obj, 2), number(obj, 3)};
      } else if (name == "B" && obj.size() == 2) {
        v.ball = polar(obj.child(1));
      } else if (!name.empty() && obj.size() == 2) {
        v.landmarks.push_back({std::string(name), polar(obj.child(1))});
      } else {
        fail(obj, "(See ...): unexpected entry");
      }
    }
    return v;
  }

  Status read(SExpr root, Percept& out) {
    bool haveTime = false;
    for (SExpr e : root) {
      if (failed()) break;
      const std::string_view head = e.head();
      if (!e.isList() || head.empty()) {
        fail(e, "expected a perceptor '(name ...)'");
      } else if (head == "time") {
        out.serverTime_s = field(e, "now");
        haveTime = true;
      } else if (head == "GS") {
        out.gameState = gameState(e);
      } else if (head == "hear") {
        out.heard.push_back(hear(e));
      } else if (head == "AgentState") {
        out.agentState = agentState(e);
      } else if (head == "See") {
        out.vision = vision(e);
      } else {
        ++out.otherPerceptors;
      }
    }
    if (!failed() && !haveTime) fail(root, "missing (time (now t))");
    return status();
  }

 private:
  std::string_view source_;
  std::optional<Error> error_;
};

}  // namespace

Result<Percept> parsePercept(std::string_view message, std::string_view source) {
  auto tree = parseSExpr(message, SExprOptions{source, 16});
  if (!tree) return tree.error();
  Percept out;
  PerceptReader reader(source);
  if (auto st = reader.read(tree->root(), out); !st) return st.error();
  return out;
}

}  // namespace scorpius::protocol
