// Trainer commands (trainer_commands.h). Every command is checked before any is applied.

#include "sim/trainer_commands.h"

#include <cmath>
#include <functional>
#include <numbers>

#include "protocol/sexpr.h"
#include "sim/referee.h"

namespace scorpius::sim {
namespace {

using protocol::SExpr;
using Action = std::function<void(const SimParams&, SimState&, std::vector<SimEvent>&)>;

struct Reader {
  std::string_view source;
  std::optional<Error> error;

  void fail(SExpr at, const std::string& what) {
    if (!error) error = protocol::makeError(source, at.valid() ? at.offset() : 0, what);
  }
  std::optional<Eigen::Vector3d> vec3(SExpr parent, std::string_view name) {
    const SExpr e = parent.find(name);
    if (!e.valid()) return std::nullopt;
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const auto n = e.number(static_cast<std::size_t>(i + 1));
      if (!n || !std::isfinite(*n)) {
        fail(e, "(" + std::string(name) + " x y z): expected three finite numbers");
        return std::nullopt;
      }
      v[i] = *n;
    }
    return v;
  }
  Side side(SExpr parent) {
    const std::string_view t = parent.find("team").child(1).atom();
    if (t == "Left" || t == "left") return Side::Left;
    if (t == "Right" || t == "right") return Side::Right;
    fail(parent, "(team Left|Right) expected");
    return Side::Unknown;
  }
};

std::optional<Action> agentCommand(Reader& r, SExpr e) {
  const Side side = r.side(e);
  const auto unum = e.find("unum").integer(1);
  if (!unum) r.fail(e, "(agent ...): missing (unum n)");
  const auto pos = r.vec3(e, "pos");
  const SExpr move = e.find("move");
  const auto battery = e.find("battery").number(1);
  if (r.error) return std::nullopt;
  std::optional<std::array<double, 4>> mv;
  if (move.valid()) {
    const auto x = move.number(1), y = move.number(2), z = move.number(3), rot = move.number(4);
    if (!x || !y || !z || !rot) {
      r.fail(move, "(move x y z rotDeg) expected");
      return std::nullopt;
    }
    mv = std::array<double, 4>{*x, *y, *z, *rot};
  }
  const auto u = static_cast<int>(*unum);
  return Action([=](const SimParams&, SimState& s, std::vector<SimEvent>&) {
    for (auto& a : s.agents) {
      if (!a.connected || a.id.side != side || a.id.unum != u) continue;
      if (pos) a.pos_m = *pos;
      if (mv) {
        a.pos_m = {(*mv)[0], (*mv)[1], (*mv)[2]};
        a.heading_rad = (*mv)[3] * std::numbers::pi / 180;
      }
      if (pos || mv) a.vel_mps.setZero();
      if (battery) a.battery = *battery;
    }
  });
}

std::optional<Action> parseOne(Reader& r, SExpr e, TrainerOutcome& out) {
  const std::string_view head = e.head();
  if (head == "kickOff") {
    const std::string_view who = e.child(1).atom();
    if (who != "Left" && who != "Right") r.fail(e, "(kickOff Left|Right) expected");
    const PlayMode m = who == "Right" ? PlayMode::KickOffRight : PlayMode::KickOffLeft;
    return Action([m](const SimParams& p, SimState& s, std::vector<SimEvent>& ev) {
      setPlayMode(p, s, m, ev);
    });
  }
  if (head == "playMode") {
    const auto m = playModeFromName(e.child(1).atom());
    if (!m) r.fail(e, "(playMode Name): unknown play mode");
    const PlayMode mode = m.value_or(PlayMode::PlayOn);
    return Action([mode](const SimParams& p, SimState& s, std::vector<SimEvent>& ev) {
      setPlayMode(p, s, mode, ev);
    });
  }
  if (head == "dropBall") {
    return Action([](const SimParams& p, SimState& s, std::vector<SimEvent>& ev) {
      placeBall(p, s, {s.ball.pos_m.x(), s.ball.pos_m.y(), p.ball.radius_m});
      setPlayMode(p, s, PlayMode::PlayOn, ev);
    });
  }
  if (head == "ball") {
    const auto pos = r.vec3(e, "pos"), vel = r.vec3(e, "vel");
    return Action([pos, vel](const SimParams& p, SimState& s, std::vector<SimEvent>&) {
      placeBall(p, s, pos.value_or(s.ball.pos_m), vel.value_or(Eigen::Vector3d::Zero()));
    });
  }
  if (head == "agent") return agentCommand(r, e);
  if (head == "reqfullstate") {
    out.fullStateRequested = true;
    return Action([](const SimParams&, SimState&, std::vector<SimEvent>&) {});
  }
  r.fail(e, "unknown monitor command '" + std::string(head.substr(0, 32)) + "'");
  return std::nullopt;
}

}  // namespace

Result<TrainerOutcome> applyTrainerCommands(const SimParams& params, SimState& state,
                                            std::string_view message, std::vector<SimEvent>& events,
                                            std::string_view source) {
  auto tree = protocol::parseSExpr(message, protocol::SExprOptions{source, 8});
  if (!tree) return tree.error();
  Reader r{source, std::nullopt};
  TrainerOutcome out;
  std::vector<Action> actions;
  for (SExpr e : tree->root()) {
    auto a = e.isList() ? parseOne(r, e, out) : std::nullopt;
    if (!e.isList()) r.fail(e, "expected a command '(name ...)'");
    if (r.error) return *r.error;
    if (a) actions.push_back(std::move(*a));
  }
  for (auto& a : actions) a(params, state, events);
  out.applied = static_cast<int>(actions.size());
  return out;
}

}  // namespace scorpius::sim
