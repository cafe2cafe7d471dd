// The agent gateway (match_server.h).

#include "sim/match_server.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "protocol/sexpr_reader.h"
#include "protocol/wire_image.h"

namespace scorpius::sim {
namespace {

constexpr auto hasSyn = [](const auto& message) { return message.syn; };

}  // namespace

MatchServer::MatchServer(SimParams params, std::uint64_t seed, MatchServerConfig config)
    : params_(std::move(params)),
      state_(makeSimState(params_, seed)),
      config_(std::move(config)),
      doorbell_(std::make_shared<Doorbell>()) {}

MatchServer::~MatchServer() = default;

void MatchServer::say(const std::string& line) const {
  const std::string full = "sim: cycle " + std::to_string(state_.cycle) + ": " + line;
  if (config_.log) {
    config_.log(full);
  } else {
    std::cerr << full << '\n';
  }
}

std::unique_ptr<protocol::AgentPort> MatchServer::connectInProcess() {
  auto pair = makeInProcessPair(doorbell_, nextInProcessId_++,
                                static_cast<std::size_t>(params_.maxMessageBytes));
  peers_.push_back({std::move(pair.server), addAgent(state_), {}, {}, 0, true, {}});
  peers_.back().source = peers_.back().conn->describe() + " message";
  return std::move(pair.agent);
}

Status MatchServer::listen(const std::string& host, std::uint16_t port) {
  return listener_.listen(host, port, "agent gateway");
}

void MatchServer::acceptTcp() {
  while (auto socket = listener_.accept()) {
    if (connectedAgents() >= config_.maxConnections) {
      ::close(socket->fd);
      ++state_.warnings.refusedConnection;
      say("agent tcp " + socket->peer + " refused: already " +
          std::to_string(config_.maxConnections) + " connections");
      continue;
    }
    peers_.push_back({makeTcpConnection(socket->fd, socket->peer,
                                        static_cast<std::size_t>(params_.maxMessageBytes)),
                      addAgent(state_),
                      {},
                      {},
                      0,
                      true,
                      {}});
    peers_.back().source = peers_.back().conn->describe() + " message";
    say("agent connected: tcp " + socket->peer);
  }
}

void MatchServer::drop(Peer& peer, const std::string& why) {
  if (!peer.alive) return;
  say("agent " + peer.conn->describe() + " disconnected: " + why);
  peer.conn->close(why);
  peer.alive = false;
  removeAgent(state_, peer.slot);
}

void MatchServer::pollPeers() {
  acceptTcp();
  for (auto& peer : peers_) {
    if (!peer.alive) continue;
    const bool open = peer.conn->poll(peer.raw);
    parseArrived(peer);
    if (!peer.alive) continue;
    if (!open) {
      const std::string why = peer.conn->closeReason();
      if (peer.conn->oversized()) ++state_.warnings.oversizedMessage;
      drop(peer, why.empty() ? "connection closed" : why);
    } else if (peer.inbox.size() > config_.maxQueuedMessages) {
      ++state_.warnings.flood;
      drop(peer,
           "flood: more than " + std::to_string(config_.maxQueuedMessages) + " messages queued");
    }
  }
}

bool MatchServer::allSynced() const {
  for (const auto& peer : peers_) {
    if (!peer.alive) continue;
    if (std::none_of(peer.inbox.begin(), peer.inbox.end(), hasSyn)) return false;
  }
  return true;
}

void MatchServer::waitForSync() {
  const auto deadline = std::chrono::steady_clock::now() + config_.syncTimeout;
  for (;;) {
    const std::uint64_t seen = doorbell_->count();
    pollPeers();
    if (allSynced()) return;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
    std::vector<pollfd> fds;
    if (listener_.listening()) fds.push_back({listener_.fd(), POLLIN, 0});
    for (const auto& peer : peers_) {
      if (peer.alive && peer.conn->socket() >= 0) fds.push_back({peer.conn->socket(), POLLIN, 0});
    }
    if (fds.empty()) {
      doorbell_->waitFor(seen, std::max(left, std::chrono::milliseconds(1)));
    } else {  // sockets and in-process agents together: poll in short slices
      ::poll(fds.data(), fds.size(), static_cast<int>(std::min<long>(left.count() + 1, 2)));
    }
  }
  for (auto& peer : peers_) {
    if (!peer.alive || std::any_of(peer.inbox.begin(), peer.inbox.end(), hasSyn)) continue;
    ++state_.warnings.syncTimeout;
    if (++peer.missedSyncs >= config_.maxMissedSyncs) {
      drop(peer, "no (syn) for " + std::to_string(peer.missedSyncs) + " cycles");
    }
  }
}

void MatchServer::parseArrived(Peer& peer) {
  // Counted before parsing, so a burst of thousands of small messages costs no parse work.
  if (peer.raw.size() + peer.inbox.size() > config_.maxQueuedMessages) {
    ++state_.warnings.flood;
    peer.raw.clear();
    drop(peer,
         "flood: more than " + std::to_string(config_.maxQueuedMessages) + " messages queued");
    return;
  }
  while (peer.alive && !peer.raw.empty()) {
    ArrivedMessage message = std::move(peer.raw.front());
    peer.raw.pop_front();
    const bool kept =
        message.typed ? takeTyped(peer, message.commands) : parseOne(peer, message.text);
    if (!kept) return;
  }
}

// An in-process agent's commands, taken as parseOne would read their text: their wire image
// where the text would pass the syntax and size checks and the reader, else the text itself.
bool MatchServer::takeTyped(Peer& peer, std::vector<protocol::Effector>& commands) {
  // The text nests one level: any depth limit of at least 1 lets it through.
  if (config_.maxNestingDepth < 1 ||
      !protocol::toWireImage(commands, static_cast<std::size_t>(params_.maxMessageBytes))) {
    return parseOne(peer, protocol::writeEffectors(commands));
  }
  Parsed p{std::move(commands), false};
  p.syn = std::any_of(p.effectors.begin(), p.effectors.end(), [](const protocol::Effector& e) {
    return std::holds_alternative<protocol::SynCommand>(e);
  });
  peer.inbox.push_back(std::move(p));
  return true;
}

// False when the agent was dropped for this message.
bool MatchServer::parseOne(Peer& peer, const std::string& message) {
  if (message.size() > static_cast<std::size_t>(params_.maxMessageBytes)) {
    ++state_.warnings.oversizedMessage;
    drop(peer, "message of " + std::to_string(message.size()) + " bytes exceeds " +
                   std::to_string(params_.maxMessageBytes));
    return false;
  }
  const std::string& source = peer.source;
  // Syntax and nesting first, with the server's depth limit (no tree is built).
  protocol::SExprReader reader(message, config_.maxNestingDepth);
  protocol::SExprReader::Token t;
  do {
    t = reader.next();
  } while (t != protocol::SExprReader::Token::End && t != protocol::SExprReader::Token::Error);
  if (t == protocol::SExprReader::Token::Error) {
    ++state_.warnings.malformedMessage;
    drop(peer, reader.error(source).message);
    return false;
  }
  auto parsed = protocol::parseEffectors(message, source);
  if (!parsed) {  // well-formed, but not our effectors: ignored and counted
    if (state_.warnings.unknownEffector++ == 0) say(parsed.error().message);
    return true;
  }
  Parsed p{std::move(parsed.value()), false};
  p.syn = std::any_of(p.effectors.begin(), p.effectors.end(), [](const protocol::Effector& e) {
    return std::holds_alternative<protocol::SynCommand>(e);
  });
  peer.inbox.push_back(std::move(p));
  return true;
}

void MatchServer::takeMessages(Peer& peer, AgentCommand& out) {
  while (!peer.inbox.empty()) {
    Parsed m = std::move(peer.inbox.front());
    peer.inbox.pop_front();
    for (auto& e : m.effectors) out.effectors.push_back(std::move(e));
    if (m.syn && config_.syncMode) {
      peer.missedSyncs = 0;
      return;
    }
  }
}

// Written over the kept list: each entry keeps its effector list's storage between cycles.
std::span<const AgentCommand> MatchServer::takeCommands() {
  std::size_t n = 0;
  for (auto& peer : peers_) {
    if (!peer.alive) continue;
    if (n == commands_.size()) commands_.emplace_back();
    AgentCommand& c = commands_[n];
    c.agent = peer.slot;
    c.effectors.clear();
    takeMessages(peer, c);
    if (!c.effectors.empty()) ++n;
  }
  return {commands_.data(), n};
}

void MatchServer::deliver(const StepEvents& events) {
  std::vector<Peer*> bySlot(state_.agents.size(), nullptr);
  for (auto& peer : peers_) {
    if (peer.alive) bySlot[peer.slot] = &peer;
  }
  for (const auto& ap : events.percepts) {
    Peer* peer = ap.agent < bySlot.size() ? bySlot[ap.agent] : nullptr;
    if (!peer) continue;
    if (!peer->conn->deliverPercept(ap.percept, scratch_)) drop(*peer, peer->conn->closeReason());
  }
}

const StepEvents& MatchServer::runCycle() {
  if (config_.syncMode) {
    waitForSync();
  } else {
    pollPeers();
  }
  step(params_, state_, takeCommands(), events_, perceptStorage_);
  deliver(events_);
  for (const auto& e : events_.events) {
    if (e.kind == EventKind::AgentRefused) {
      say("init refused for slot " + std::to_string(e.agent) + " (team full, taken or third team)");
    }
  }
  peers_.erase(std::remove_if(peers_.begin(), peers_.end(), [](const Peer& p) { return !p.alive; }),
               peers_.end());
  return events_;
}

std::size_t MatchServer::connectedAgents() const {
  return static_cast<std::size_t>(
      std::count_if(peers_.begin(), peers_.end(), [](const Peer& p) { return p.alive; }));
}

}  // namespace scorpius::sim
