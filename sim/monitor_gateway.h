#pragma once
// MonitorGateway: TCP 3200 of the embedded server. Every client gets the stream rcssserver3d
// writes (protocol::MonitorEncoder: a full state on connect, when agents join or change, and
// after (reqfullstate); deltas otherwise), one message per `stepCycles` cycles (0.04 s, the
// server's $monitorStep), 4-byte framed. Clients may send trainer commands (trainer_commands.h);
// a bad command is logged and ignored, a broken stream closes that client only.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/sim_state.h"

namespace scorpius::sim {

struct MonitorGatewayConfig {
  int stepCycles = 2;  // 0.04 s at 0.02 s cycles
  std::size_t maxCommandBytes = 4096;
  std::function<void(const std::string&)> log;  // default: stderr
};

class MonitorGateway {
 public:
  explicit MonitorGateway(MonitorGatewayConfig config = {});
  ~MonitorGateway();
  MonitorGateway(const MonitorGateway&) = delete;
  MonitorGateway& operator=(const MonitorGateway&) = delete;

  Status listen(const std::string& host = "127.0.0.1", std::uint16_t port = 3200);
  [[nodiscard]] std::uint16_t port() const;

  // Once per cycle, after step(): accepts clients, applies their commands to the state (events
  // of those commands are appended) and, every stepCycles, sends each client its next message.
  void update(const SimParams& params, SimState& state, std::vector<SimEvent>& events);
  [[nodiscard]] std::size_t clients() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scorpius::sim
