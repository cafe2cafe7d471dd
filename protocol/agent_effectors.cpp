// Effector messages: the server-side reader and the agent-side writer (agent_effectors.h).

#include "protocol/agent_effectors.h"

#include <array>
#include <cmath>
#include <optional>

#include "protocol/sexpr.h"
#include "protocol/sexpr_reader.h"

namespace scorpius::protocol {
namespace {

// Heterogeneous Nao types are 0..4 in rcssserver3d 0.7; the reader leaves room for more.
constexpr int kMaxRobotType = 99;
// The deepest effector, (init (unum n)(teamname X)), nests 2 levels.
constexpr std::size_t kEffectorMaxDepth = 8;

// Reads child i of e as a finite number or explains what is wrong at its position.
struct ArgReader {
  std::string_view source;
  std::optional<Error> error;

  double number(SExpr e, std::size_t i) {
    if (error) return 0.0;
    const auto v = e.number(i);
    if (!v || !std::isfinite(*v)) {
      const SExpr arg = e.child(i);
      const std::size_t at = arg.valid() ? arg.offset() : e.offset();
      error = makeError(source, at,
                        std::string("(") + std::string(e.head()) + " ...): argument " +
                            std::to_string(i) + " must be a finite number");
      return 0.0;
    }
    return *v;
  }
  void arity(SExpr e, std::size_t minArgs, std::size_t maxArgs) {
    if (error) return;
    const std::size_t args = e.size() - 1;
    if (args < minArgs || args > maxArgs) {
      error = makeError(source, e.offset(),
                        std::string("(") + std::string(e.head()) + " ...): expected " +
                            std::to_string(minArgs) + (minArgs == maxArgs ? "" : "..") +
                            (minArgs == maxArgs ? "" : std::to_string(maxArgs)) +
                            " arguments, found " + std::to_string(args));
    }
  }
};

Result<Effector> parseInit(SExpr e, ArgReader& args) {
  InitCommand init;
  bool haveTeam = false;
  for (std::size_t i = 1; i < e.size(); ++i) {
    const SExpr part = e.child(i);
    if (part.head() == "unum") {
      args.arity(part, 1, 1);
      const double u = args.number(part, 1);
      if (!args.error && (u < 0 || u > 99 || u != std::floor(u))) {
        return makeError(args.source, part.offset(), "(init (unum n)): n must be 0..99");
      }
      init.unum = static_cast<int>(u);
    } else if (part.head() == "teamname" && part.size() == 2 && part.child(1).isAtom()) {
      init.teamName = std::string(part.child(1).atom());
      haveTeam = true;
    } else {
      return makeError(args.source, part.offset(),
                       "(init ...): expected (unum n) or (teamname name)");
    }
  }
  if (args.error) return *args.error;
  if (!haveTeam) return makeError(args.source, e.offset(), "(init ...): missing (teamname name)");
  return Effector{init};
}

Result<Effector> parseScene(SExpr e, ArgReader& args) {
  args.arity(e, 1, 2);
  if (args.error) return *args.error;
  if (!e.child(1).isAtom()) return makeError(args.source, e.offset(), "(scene path): bad path");
  SceneCommand scene{std::string(e.child(1).atom()), -1};
  if (e.size() == 3) {
    // Checked before the conversion: a huge or fractional type is an error, not UB.
    const double type = args.number(e, 2);
    if (args.error) return *args.error;
    if (type < 0 || type > kMaxRobotType || type != std::floor(type)) {
      return makeError(
          args.source, e.child(2).offset(),
          "(scene path type): type must be an integer 0.." + std::to_string(kMaxRobotType));
    }
    scene.robotType = static_cast<int>(type);
  }
  return Effector{scene};
}

Result<Effector> parseOne(SExpr e, ArgReader& args) {
  const std::string_view head = e.head();
  if (head == "scene") return parseScene(e, args);
  if (head == "init") return parseInit(e, args);
  if (head == "say") {
    args.arity(e, 1, 1);
    if (args.error) return *args.error;
    if (!e.child(1).isAtom()) return makeError(args.source, e.offset(), "(say msg): bad message");
    return Effector{SayCommand{std::string(e.child(1).atom())}};
  }
  if (head == "catch" || head == "syn") {
    args.arity(e, 0, 0);
    if (args.error) return *args.error;
    return head == "catch" ? Effector{CatchCommand{}} : Effector{SynCommand{}};
  }
  Effector out;
  if (head == "beam") {
    args.arity(e, 3, 3);
    out = BeamCommand{args.number(e, 1), args.number(e, 2), args.number(e, 3)};
  } else if (head == "drive") {
    args.arity(e, 3, 3);
    out = DriveCommand{args.number(e, 1), args.number(e, 2), args.number(e, 3)};
  } else if (head == "kick") {
    args.arity(e, 2, 2);
    out = KickCommand{args.number(e, 1), args.number(e, 2)};
  } else if (head == "pantilt") {
    args.arity(e, 2, 2);
    out = PanTiltCommand{args.number(e, 1), args.number(e, 2)};
  } else if (isNaoJointEffector(head)) {
    args.arity(e, 1, 1);
    out = JointCommand{std::string(head), args.number(e, 1)};
  } else {
    return makeError(args.source, e.offset(),
                     "unknown effector '" + std::string(head.substr(0, 32)) + "'");
  }
  if (args.error) return *args.error;
  return out;
}

void appendAtom(std::string& out, std::string_view head, std::initializer_list<double> values) {
  out += '(';
  out += head;
  for (double v : values) {
    out += ' ';
    appendNumber(out, v);
  }
  out += ')';
}

// The effectors an agent sends every cycle, (drive x y z), (beam x y z), (kick p e),
// (pantilt p t), (say m), (catch) and (syn), read while tokenizing, with the tree reader's
// conversions (parseDouble, finite only). Anything else (init, scene, joints, a wrong arity, a
// bad number, a syntax error) returns false and parseEffectors asks the tree reader, so where
// this succeeds its result is the tree reader's and errors always come from the tree reader.
bool readCommonEffectors(std::string_view message, std::vector<Effector>& out) {
  using Token = SExprReader::Token;
  SExprReader r(message, kEffectorMaxDepth);
  for (Token t = r.next(); t != Token::End; t = r.next()) {
    if (t != Token::Open || r.next() != Token::Atom) return false;
    const std::string_view head = r.atom();
    if (head == "say") {
      if (r.next() != Token::Atom) return false;
      const std::string_view said = r.atom();
      if (r.next() != Token::Close) return false;
      out.emplace_back(SayCommand{std::string(said)});
      continue;
    }
    std::array<double, 3> v{};
    std::size_t n = 0;
    for (t = r.next(); t == Token::Atom && n < v.size(); t = r.next()) {
      const auto d = parseDouble(r.atom());
      if (!d || !std::isfinite(*d)) return false;
      v[n++] = *d;
    }
    if (t != Token::Close) return false;
    if (n == 0 && head == "syn") {
      out.emplace_back(SynCommand{});
    } else if (n == 3 && head == "drive") {
      out.emplace_back(DriveCommand{v[0], v[1], v[2]});
    } else if (n == 2 && head == "kick") {
      out.emplace_back(KickCommand{v[0], v[1]});
    } else if (n == 2 && head == "pantilt") {
      out.emplace_back(PanTiltCommand{v[0], v[1]});
    } else if (n == 3 && head == "beam") {
      out.emplace_back(BeamCommand{v[0], v[1], v[2]});
    } else if (n == 0 && head == "catch") {
      out.emplace_back(CatchCommand{});
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

Result<std::vector<Effector>> parseEffectors(std::string_view message, std::string_view source) {
  if (std::vector<Effector> common; readCommonEffectors(message, common)) return common;
  auto tree = parseSExpr(message, SExprOptions{source, kEffectorMaxDepth});
  if (!tree) return tree.error();
  ArgReader args{source, std::nullopt};
  std::vector<Effector> out;
  for (SExpr e : tree->root()) {
    if (!e.isList() || e.head().empty()) {
      return makeError(source, e.offset(), "expected an effector '(name ...)'");
    }
    auto one = parseOne(e, args);
    if (!one) return one.error();
    out.push_back(std::move(one.value()));
  }
  return out;
}

void appendEffector(std::string& out, const Effector& command) {
  struct Writer {
    std::string& out;
    void operator()(const SceneCommand& c) const {
      out += "(scene " + c.path;
      if (c.robotType >= 0) out += " " + std::to_string(c.robotType);
      out += ')';
    }
    void operator()(const InitCommand& c) const {
      out += "(init (unum " + std::to_string(c.unum) + ")(teamname " + c.teamName + "))";
    }
    void operator()(const BeamCommand& c) const {
      appendAtom(out, "beam", {c.x_m, c.y_m, c.rot_deg});
    }
    void operator()(const DriveCommand& c) const { appendAtom(out, "drive", {c.x, c.y, c.z}); }
    void operator()(const KickCommand& c) const {
      appendAtom(out, "kick", {c.elevation_deg, c.power});
    }
    void operator()(const PanTiltCommand& c) const {
      appendAtom(out, "pantilt", {c.pan_deg, c.tilt_deg});
    }
    void operator()(const SayCommand& c) const { out += "(say " + c.message + ")"; }
    void operator()(const CatchCommand&) const { out += "(catch)"; }
    void operator()(const JointCommand& c) const { appendAtom(out, c.joint, {c.velocity_radps}); }
    void operator()(const SynCommand&) const { out += "(syn)"; }
  };
  std::visit(Writer{out}, command);
}

std::string writeEffectors(std::span<const Effector> commands) {
  std::string out;
  for (const auto& c : commands) appendEffector(out, c);
  return out;
}

bool isNaoJointEffector(std::string_view name) {
  if (name == "he1" || name == "he2") return true;
  if (name.size() != 4) return false;
  const std::string_view limb = name.substr(0, 3);
  const char n = name[3];
  if (limb == "lae" || limb == "rae") return n >= '1' && n <= '4';
  if (limb == "lle" || limb == "rle") return n >= '1' && n <= '7';
  return false;
}

bool isValidSayMessage(std::string_view message, std::size_t maxLength) {
  if (message.empty() || message.size() > maxLength) return false;
  for (unsigned char c : message) {
    if (c < 0x21 || c > 0x7E || c == '(' || c == ')') return false;
  }
  return true;
}

}  // namespace scorpius::protocol
