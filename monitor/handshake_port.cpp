#include "monitor/handshake_port.h"

#include <variant>

#include "protocol/agent_effectors.h"

namespace scorpius::cli {

Status HandshakePort::send(std::string_view effectors) {
  const bool handshake = effectors.find("(scene") != std::string_view::npos ||
                         effectors.find("(init") != std::string_view::npos;
  if (!handshake) return inner_->send(effectors);
  auto parsed = protocol::parseEffectors(effectors, "handshake message");
  if (!parsed) return parsed.error();
  for (protocol::Effector& e : *parsed) {
    if (auto* init = std::get_if<protocol::InitCommand>(&e); init && rewrite_.unum > 0) {
      init->unum = rewrite_.unum;
    }
    if (auto* scene = std::get_if<protocol::SceneCommand>(&e); scene && !rewrite_.scene.empty()) {
      scene->path = rewrite_.scene;
    }
  }
  return inner_->send(protocol::writeEffectors(*parsed));
}

}  // namespace scorpius::cli
