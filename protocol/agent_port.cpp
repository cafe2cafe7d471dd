// AgentPort's message forms over its text (agent_port.h).

#include "protocol/agent_port.h"

namespace scorpius::protocol {

Status AgentPort::sendEffectors(std::vector<Effector> commands) {
  return send(writeEffectors(commands));
}

Result<std::optional<Percept>> AgentPort::receivePercept(std::chrono::milliseconds timeout,
                                                         std::string_view source) {
  auto got = receive(timeout);
  if (!got) return got.error();
  if (!got.value()) return std::optional<Percept>{};
  auto parsed = parsePercept(*got.value(), source);
  if (!parsed) return parsed.error();
  return std::optional<Percept>{std::move(parsed.value())};
}

}  // namespace scorpius::protocol
