#include "tests/agent_world/sim_harness.h"

#include <stdexcept>

#include "sim/trainer_commands.h"

namespace scorpius::agent {
namespace {

sim::MatchServerConfig quietConfig() {
  sim::MatchServerConfig c;
  c.log = [](const std::string&) {};
  return c;
}

}  // namespace

SimHarness::SimHarness(std::uint64_t seed)
    : server_(sim::defaultSimParams(), seed, quietConfig()) {}

SimPlayer& SimHarness::addPlayer(const std::string& team, int unum,
                                 std::function<void(const WorldModel&, Action&)> decide) {
  SimPlayer p;
  p.port = server_.connectInProcess();
  ConnectionConfig cfg;
  cfg.teamName = team;
  cfg.unum = unum;
  p.conn = std::make_unique<AgentConnection>(*p.port, cfg);
  p.world = std::make_unique<WorldEstimator>(params, team, unum);
  p.decide = std::move(decide);
  if (Status s = p.conn->start(); !s) throw std::runtime_error(s.error().message);
  players_.push_back(std::move(p));
  return players_.back();
}

void SimHarness::cycle() {
  const sim::StepEvents ev = server_.runCycle();
  events_.insert(events_.end(), ev.events.begin(), ev.events.end());
  for (auto& p : players_) {
    auto got = p.conn->poll(std::chrono::milliseconds(0));
    if (!got) throw std::runtime_error(got.error().message);
    if (!got.value()) continue;
    p.world->update(got.value()->percept);
    if (!got.value()->yourTurn) continue;
    Action a;
    p.decide(p.world->model(), a);
    if (a.panTilt_rad) p.world->notePanTilt(a.panTilt_rad->x(), a.panTilt_rad->y());
    if (Status s = p.conn->send(a); !s) throw std::runtime_error(s.error().message);
  }
}

bool SimHarness::cyclesUntilReady(int maxCycles) {
  for (int i = 0; i < maxCycles; ++i) {
    cycle();
    bool all = true;
    for (const auto& p : players_) all = all && p.conn->ready();
    if (all) return true;
  }
  return false;
}

void SimHarness::trainer(const std::string& commands) {
  std::vector<sim::SimEvent> ev;
  auto r = sim::applyTrainerCommands(server_.params(), server_.mutableState(), commands, ev);
  if (!r) throw std::runtime_error(r.error().message);
  events_.insert(events_.end(), ev.begin(), ev.end());
}

const sim::AgentBody* SimHarness::body(Side side, int unum) const {
  for (const auto& a : server_.state().agents) {
    if (a.connected && a.id.side == side && a.id.unum == unum) return &a;
  }
  return nullptr;
}

}  // namespace scorpius::agent
