#pragma once
// HandshakePort: an AgentPort wrapper that changes what one player asks for in its handshake.
// agent::Team sends the embedded server's scene name and numbers its players by port order
// (1..n). Against a stock rcssserver3d the scene must be the project's sphere body
// (assets/scenes/sphere-agent.rsg, by absolute path), and `scorpius team --unum N` plays one
// player with number N; so this rewrites (scene ...) and (init (unum ...)) and passes every
// other message through. The server's GS then names N, and the world model and the formation
// role follow it.

#include <memory>
#include <string>

#include "protocol/agent_port.h"

namespace scorpius::cli {

struct HandshakeRewrite {
  std::string scene;  // empty: keep the team's scene
  int unum = 0;       // 0: keep the team's number
};

class HandshakePort final : public protocol::AgentPort {
 public:
  HandshakePort(std::unique_ptr<protocol::AgentPort> inner, HandshakeRewrite rewrite)
      : inner_(std::move(inner)), rewrite_(std::move(rewrite)) {}

  Status send(std::string_view effectors) override;
  Result<std::optional<std::string>> receive(std::chrono::milliseconds timeout) override {
    return inner_->receive(timeout);
  }
  void close() override { inner_->close(); }

 private:
  std::unique_ptr<protocol::AgentPort> inner_;
  HandshakeRewrite rewrite_;
};

}  // namespace scorpius::cli
