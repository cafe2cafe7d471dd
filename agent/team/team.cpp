#include "agent/team/team.h"

#include <chrono>
#include <optional>
#include <utility>

namespace scorpius::agent {

Team::Team(TeamConfig config, PlayAssets assets)
    : config_(std::move(config)), assets_(std::move(assets)) {}

Result<TeamEngines> TeamEngines::load(const std::string& assetDir) {
  auto engines = loadPlayEngines(assetDir);
  if (!engines) return engines.error();
  return TeamEngines{assetDir, std::move(engines.value().strategy),
                     std::move(engines.value().passType), std::move(engines.value().positioning)};
}

Result<const TeamEngines*> TeamEngineCache::forDir(const std::string& assetDir) {
  for (const auto& set : sets_) {
    if (set->assetDir == assetDir) return set.get();
  }
  auto loaded = TeamEngines::load(assetDir);
  if (!loaded) return loaded.error();
  sets_.push_back(std::make_unique<TeamEngines>(std::move(loaded.value())));
  return sets_.back().get();
}

namespace {

// loadPlayAssets' files in its order (params, formation, then the engines when the caller
// gave none), with the caller's engines cloned in; then the server profile's body.
Result<PlayAssets> teamAssets(const TeamConfig& config, const TeamEngines* shared) {
  auto params = loadAgentParams(config.assetDir + "/params/agent.json");
  if (!params) return params.error();
  auto form = loadFormation(config.assetDir + "/formations/" + config.formation + ".json");
  if (!form) return form.error();
  std::optional<PlayAssets> assets;
  if (shared) {
    assets.emplace(PlayAssets{params.value(), std::move(form.value()), shared->strategy.clone(),
                              shared->passType.clone(), shared->positioning.clone()});
  } else {
    auto own = TeamEngines::load(config.assetDir);
    if (!own) return own.error();
    assets.emplace(PlayAssets{params.value(), std::move(form.value()),
                              std::move(own.value().strategy), std::move(own.value().passType),
                              std::move(own.value().positioning)});
  }
  if (!config.serverProfile.empty()) {  // the body of the server we play on (team_config.h)
    auto body = loadBodyForServerProfile(config.serverProfile, assets->params.body);
    if (!body) return body.error();
    assets->params = withServerBody(assets->params, body.value());
  }
  return std::move(*assets);
}

}  // namespace

Result<std::unique_ptr<Team>> Team::create(
    TeamConfig config, std::vector<std::unique_ptr<protocol::AgentPort>> ports) {
  return createWith(std::move(config), std::move(ports), nullptr);
}

Result<std::unique_ptr<Team>> Team::create(TeamConfig config,
                                           std::vector<std::unique_ptr<protocol::AgentPort>> ports,
                                           const TeamEngines& engines) {
  if (engines.assetDir != config.assetDir) {
    return Error{"team " + config.name + ": fuzzy engines loaded from " + engines.assetDir +
                 ", the team plays from " + config.assetDir};
  }
  return createWith(std::move(config), std::move(ports), &engines);
}

Result<std::unique_ptr<Team>> Team::createWith(
    TeamConfig config, std::vector<std::unique_ptr<protocol::AgentPort>> ports,
    const TeamEngines* engines) {
  const std::string who = "team " + config.name;
  if (ports.empty()) return Error{who + ": no ports to play over"};
  if (ports.size() > 11) {
    return Error{who + ": " + std::to_string(ports.size()) + " ports, at most 11 players"};
  }
  auto assets = teamAssets(config, engines);
  if (!assets) return Error{who + ": " + assets.error().message};
  std::unique_ptr<Team> team(new Team(std::move(config), std::move(assets.value())));
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const int unum = static_cast<int>(i) + 1;
    ConnectionConfig cc;
    cc.teamName = team->config_.name;
    cc.unum = unum;
    Player p;
    p.port = std::move(ports[i]);
    p.conn = std::make_unique<AgentConnection>(*p.port, cc);
    p.world = std::make_unique<WorldEstimator>(team->assets_.params, cc.teamName, unum);
    p.brain = std::make_unique<PlayerBrain>(team->assets_, team->config_.switches);
    p.brain->setBallPathsInTraces(team->config_.ballPathsInTraces);
    if (Status s = p.conn->start(); !s)
      return Error{who + " #" + std::to_string(unum) + ": " + s.error().message};
    team->players_.push_back(std::move(p));
  }
  team->traces_.resize(team->players_.size());
  return team;
}

Status Team::step() {
  for (std::size_t i = 0; i < players_.size(); ++i) {
    if (Status s = stepPlayer(i); !s) return s;
  }
  return Ok{};
}

// Answers every percept that arrived (one per server cycle), so each cycle gets its (syn).
Status Team::stepPlayer(std::size_t i) {
  Player& pl = players_[i];
  // Named only when there is an error to report: a cycle should not build strings.
  const auto who = [&] { return "team " + config_.name + " #" + std::to_string(i + 1); };
  std::chrono::milliseconds wait = config_.pollTimeout;
  for (;;) {
    auto got = pl.conn->poll(wait);
    wait = std::chrono::milliseconds(0);
    if (!got) return Error{who() + ": " + got.error().message};
    if (!got.value()) return Ok{};
    pl.world->update(got.value()->percept);
    const bool yourTurn = got.value()->yourTurn;
    pl.conn->recycle(std::move(got.value()->percept));
    if (!yourTurn) continue;
    const Side side = pl.conn->id().side;
    if (config_.hint != Side::Unknown && side != config_.hint) {
      return Error{who() + ": the server gave side " + std::string(sideName(side)) + ", expected " +
                   std::string(sideName(config_.hint))};
    }
    Action a;
    pl.brain->decide(pl.world->model(), a, traces_[i]);
    if (a.panTilt_rad) pl.world->notePanTilt(a.panTilt_rad->x(), a.panTilt_rad->y());
    if (Status s = pl.conn->send(a); !s) return Error{who() + ": " + s.error().message};
    ++decisions_;
  }
}

Side Team::side() const {
  for (const auto& p : players_) {
    if (p.conn->ready()) return p.conn->id().side;
  }
  return Side::Unknown;
}

bool Team::ready() const {
  for (const auto& p : players_) {
    if (!p.conn->ready()) return false;
  }
  return true;
}

const WorldModel& Team::worldOf(std::size_t i) const {
  return players_.at(i).world->model();
}

}  // namespace scorpius::agent
