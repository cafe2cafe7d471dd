// parsePercept: the agent-side reader of perceptor messages (agent_perceptors.h).

#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>

#include "protocol/agent_perceptors.h"
#include "protocol/sexpr.h"
#include "protocol/sexpr_reader.h"

namespace scorpius::protocol {
namespace {

// Wire integers larger than this are not numbers any server sends; an int holds them all.
constexpr double kMaxWholeNumber = 1e9;
// Perceptor messages nest 4 levels (See, P, part, pol); a Nao's joint lists fewer.
constexpr std::size_t kPerceptMaxDepth = 16;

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
    // Every argument is an atom: a list where the team or the message stands would be read
    // as an empty string and written back as a different form (fuzz_percept, session 5).
    for (std::size_t k = 1; k < e.size(); ++k) {
      if (!e.child(k).isAtom()) {
        fail(e.child(k), "(hear ...): argument " + std::to_string(k) + " is not an atom");
        return h;
      }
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

// The streaming path: reads the layouts servers write ("(time (now t))(GS ...)(See ...)", each
// entry in its one exact form) straight into a Percept while tokenizing, with no tree. It
// accepts a strict subset of what PerceptReader accepts and, for that subset, computes every
// field with the same conversions (parseDouble, the same rounding and range checks), so its
// result is PerceptReader's. On anything else (another order of arguments, extra or repeated
// fields, a number that is not finite, a syntax error) it gives up, and parsePercept asks
// PerceptReader, which reads the general form or writes the error message.
class PerceptStream {
 public:
  explicit PerceptStream(std::string_view text) : r_(text, kPerceptMaxDepth) {}

  bool read(Percept& out) {
    bool haveTime = false;
    for (;;) {
      const Token t = r_.next();
      if (t == Token::End) return haveTime;
      std::string_view head;
      if (t != Token::Open || !atom(head)) return false;
      bool ok = true;
      if (head == "time") {
        ok = timeBody(out.serverTime_s);
        haveTime = true;
      } else if (head == "GS") {
        ok = gameStateBody(out.gameState.emplace());
      } else if (head == "hear") {
        ok = hearBody(out.heard.emplace_back());
      } else if (head == "AgentState") {
        ok = agentStateBody(out.agentState.emplace());
      } else if (head == "See") {
        ok = visionBody(out.vision.emplace());
      } else {
        ok = r_.skipToDepth(0);
        ++out.otherPerceptors;
      }
      if (!ok) return false;
    }
  }

 private:
  using Token = SExprReader::Token;

  bool atom(std::string_view& a) {
    if (r_.next() != Token::Atom) return false;
    a = r_.atom();
    return true;
  }
  bool close() { return r_.next() == Token::Close; }
  // '(' name: a list that starts with an atom.
  bool open(std::string_view& name) { return r_.next() == Token::Open && atom(name); }
  static bool number(std::string_view a, double& v) {
    if (scanShortDouble(a, v)) return true;  // always finite
    const auto d = parseDouble(a);
    if (!d || !std::isfinite(*d)) return false;
    v = *d;
    return true;
  }
  bool number(double& v) {
    bool isShort = false;
    if (r_.nextShortDouble(v, isShort) != Token::Atom) return false;
    return isShort || number(r_.atom(), v);
  }
  bool whole(int& v, bool roundIt) {
    double d = 0;
    if (!number(d)) return false;
    const double w = roundIt ? std::round(d) : std::trunc(d);
    if (std::abs(w) > kMaxWholeNumber) return false;
    v = static_cast<int>(w);
    return true;
  }
  // (name v) with one number, after its name was read; a name already seen gives up.
  bool once(unsigned& seen, unsigned bit) {
    if (seen & bit) return false;
    seen |= bit;
    return true;
  }
  bool polar(Polar& p) {  // (pol d h v)
    std::string_view name;
    return open(name) && name == "pol" && number(p.dist_m) && number(p.horizontal_deg) &&
           number(p.vertical_deg) && close();
  }

  bool timeBody(double& now) {  // (now t))
    std::string_view name;
    return open(name) && name == "now" && number(now) && close() && close();
  }

  bool gameStateBody(GameStatePercept& gs) {
    unsigned seen = 0;
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      std::string_view name, value;
      if (t != Token::Open || !atom(name)) return false;
      bool ok = false;
      if (name == "unum" && once(seen, 1)) {
        ok = whole(gs.unum.emplace(), false);
      } else if (name == "team" && once(seen, 2) && atom(value)) {
        gs.team = value == "left" ? Side::Left : (value == "right" ? Side::Right : Side::Unknown);
        ok = gs.team != Side::Unknown;
      } else if (name == "sl" && once(seen, 4)) {
        ok = whole(gs.scoreLeft, false);
      } else if (name == "sr" && once(seen, 8)) {
        ok = whole(gs.scoreRight, false);
      } else if (name == "t" && once(seen, 16)) {
        ok = number(gs.gameTime_s);
      } else if (name == "pm" && once(seen, 32) && atom(value)) {
        const auto mode = playModeFromName(value);
        ok = mode.has_value();
        if (ok) gs.playMode = *mode;
      }
      if (!ok || !close()) return false;
    }
    return (seen & 48) == 48;  // (t ...) and (pm ...) are required
  }

  bool hearBody(HeardMessage& h) {  // [team] time self|direction message)
    std::array<std::string_view, 4> a;
    std::size_t n = 0;
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      if (t != Token::Atom || n == a.size()) return false;
      a[n++] = r_.atom();
    }
    if (n != 3 && n != 4) return false;
    std::size_t i = 0;
    if (n == 4) h.team = std::string(a[i++]);
    if (!number(a[i++], h.gameTime_s)) return false;
    if (a[i] == "self") {
      h.self = true;
    } else if (!number(a[i], h.direction_deg)) {
      return false;
    }
    h.message = std::string(a[i + 1]);
    return true;
  }

  bool agentStateBody(AgentStatePercept& s) {
    unsigned seen = 0;
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      std::string_view name;
      if (t != Token::Open || !atom(name)) return false;
      bool ok = false;
      if (name == "pan_tilt" && once(seen, 1)) {
        ok = whole(s.pan_deg, true) && whole(s.tilt_deg, true);
      } else if (name == "battery" && once(seen, 2)) {
        ok = number(s.battery);
      } else if (name == "temp" && once(seen, 4)) {
        ok = number(s.temperature);
      }
      if (!ok || !close()) return false;
    }
    return true;
  }

  bool playerBody(SeenPlayer& p) {  // (team X) (id n) (pol ...) | (part (pol ...)), any order
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      std::string_view name, value;
      if (t != Token::Open || !atom(name)) return false;
      bool ok = false;
      if (name == "team") {
        ok = atom(value) && close();
        p.team = std::string(value);
      } else if (name == "id") {
        ok = whole(p.id, false) && close();
      } else if (name == "pol") {
        SeenPart& part = p.parts.emplace_back();
        ok = number(part.pol.dist_m) && number(part.pol.horizontal_deg) &&
             number(part.pol.vertical_deg) && close();
      } else {
        SeenPart& part = p.parts.emplace_back();
        part.name = std::string(name);
        ok = polar(part.pol) && close();
      }
      if (!ok) return false;
    }
    return true;
  }

  bool visionBody(Vision& v) {
    // One allocation per list for a full field's (See ...): 8 flags and posts, 21 others
    // (growing from empty took 4 and 6).
    v.landmarks.reserve(8);
    v.players.reserve(21);
    for (Token t = r_.next(); t != Token::Close; t = r_.next()) {
      std::string_view name;
      if (t != Token::Open || !atom(name)) return false;
      bool ok = false;
      if (name == "P") {
        ok = playerBody(v.players.emplace_back());
      } else if (name == "L") {
        SeenLine& l = v.lines.emplace_back();
        ok = polar(l.a) && polar(l.b) && close();
      } else if (name == "mypos") {
        auto& m = v.myPos_m.emplace();
        ok = number(m[0]) && number(m[1]) && number(m[2]) && close();
      } else if (name == "B") {
        ok = polar(v.ball.emplace()) && close();
      } else {
        SeenLandmark& l = v.landmarks.emplace_back();
        l.name = std::string(name);
        ok = polar(l.pol) && close();
      }
      if (!ok) return false;
    }
    return true;
  }

  SExprReader r_;
};

}  // namespace

Result<Percept> parsePerceptGeneral(std::string_view message, std::string_view source) {
  auto tree = parseSExpr(message, SExprOptions{source, kPerceptMaxDepth});
  if (!tree) return tree.error();
  Percept out;
  PerceptReader reader(source);
  if (auto st = reader.read(tree->root(), out); !st) return st.error();
  return out;
}

bool readServerLayout(std::string_view message, Percept& out) {
  // The tree reader refuses texts of 4 GiB and more; leave those to it.
  if (message.size() >= std::numeric_limits<std::uint32_t>::max()) return false;
  out = Percept{};
  return PerceptStream(message).read(out);
}

Result<Percept> parsePercept(std::string_view message, std::string_view source) {
  Percept out;
  if (readServerLayout(message, out)) return out;
  return parsePerceptGeneral(message, source);
}

}  // namespace scorpius::protocol
