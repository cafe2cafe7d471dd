#include "agent/connection/agent_connection.h"

#include <utility>
#include <vector>

#include "protocol/agent_effectors.h"

namespace scorpius::agent {

AgentConnection::AgentConnection(protocol::AgentPort& port, ConnectionConfig config)
    : port_(port),
      config_(std::move(config)),
      who_(config_.teamName + " #" + std::to_string(config_.unum)),
      perceptSource_(who_ + ": perceptor message") {
  id_.unum = static_cast<std::uint8_t>(config_.unum);
}

Status AgentConnection::sendText(std::string text) {
  if (config_.syncMode) text += "(syn)";
  return port_.send(text);
}

Status AgentConnection::start() {
  std::vector<protocol::Effector> cmds{protocol::SceneCommand{config_.scene, config_.robotType}};
  phase_ = Phase::SceneSent;
  return sendText(protocol::writeEffectors(cmds));
}

Result<std::optional<Polled>> AgentConnection::poll(std::chrono::milliseconds timeout) {
  auto got = port_.receivePercept(timeout, perceptSource_);
  if (!got) return got.error();
  if (!got.value()) return std::optional<Polled>{};
  Polled out{std::move(*got.value()), false};
  if (const auto& gs = out.percept.gameState; gs && gs->unum && gs->team != Side::Unknown) {
    id_ = {gs->team, static_cast<std::uint8_t>(*gs->unum)};
  }
  switch (phase_) {
    case Phase::Idle:
      return Error{who_ + ": perceptor message before (scene ...) was sent"};
    case Phase::SceneSent: {
      std::vector<protocol::Effector> init{protocol::InitCommand{config_.unum, config_.teamName}};
      phase_ = Phase::InitSent;
      if (auto st = sendText(protocol::writeEffectors(init)); !st) return st.error();
      break;
    }
    case Phase::InitSent:
      if (id_.side != Side::Unknown && id_.unum != 0) {
        phase_ = Phase::Ready;
        out.yourTurn = true;
      } else if (auto st = sendText(""); !st) {
        return st.error();
      }
      break;
    case Phase::Ready:
      out.yourTurn = true;
      break;
  }
  return std::optional<Polled>{std::move(out)};
}

Status AgentConnection::send(const Action& action) {
  return port_.sendEffectors(toEffectors(action, config_.syncMode));
}

}  // namespace scorpius::agent
