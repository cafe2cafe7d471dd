#include "monitor/tcp_agent_port.h"

#include <utility>

namespace scorpius::cli {

using Clock = std::chrono::steady_clock;

TcpAgentPort::TcpAgentPort(Endpoint endpoint, std::size_t maxMessageBytes)
    : endpoint_(std::move(endpoint)),
      frames_(maxMessageBytes, endpoint_.str()),
      buffer_(std::size_t{1} << 16) {}

Result<std::unique_ptr<TcpAgentPort>> TcpAgentPort::connect(const Endpoint& endpoint,
                                                            std::chrono::milliseconds timeout) {
  auto port = std::make_unique<TcpAgentPort>(endpoint);
  if (Status s = port->open(timeout); !s) return s.error();
  return port;
}

Status TcpAgentPort::open(std::chrono::milliseconds timeout) {
  if (closed_) return Error{endpoint_.str() + ": agent port is closed"};
  auto conn = TcpConnection::connect(endpoint_, timeout);
  if (!conn) return conn.error();
  connection_ = std::move(conn).value();
  return Ok{};
}

Status TcpAgentPort::flushQueued() {
  std::vector<std::string> queued = std::move(queued_);
  queued_.clear();
  for (const std::string& framed : queued) {
    if (Status s = connection_.sendAll(framed); !s) return s;
  }
  return Ok{};
}

Status TcpAgentPort::send(std::string_view effectors) {
  if (!failure_.empty()) return Error{failure_};
  if (closed_) return Error{endpoint_.str() + ": agent port is closed"};
  auto framed = protocol::encodeFrame(effectors);
  if (!framed) return Error{endpoint_.str() + ": " + framed.error().message};
  if (!connection_.isOpen()) {
    queued_.push_back(std::move(framed).value());
    return Ok{};
  }
  if (Status s = connection_.sendAll(*framed); !s) {
    failure_ = s.error().message;
    return s;
  }
  return Ok{};
}

Result<std::optional<std::string>> TcpAgentPort::receive(std::chrono::milliseconds timeout) {
  if (allowanceUsed()) return std::optional<std::string>();
  std::string payload;
  if (frames_.pop(payload)) return handOut(std::move(payload));
  if (!failure_.empty()) return Error{failure_};
  if (!connection_.isOpen()) return Error{endpoint_.str() + ": agent port is not connected"};
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    auto got = connection_.receive(buffer_.data(), buffer_.size(),
                                   std::max(left, std::chrono::milliseconds(0)));
    if (!got) {
      failure_ = got.error().message;
      return got.error();
    }
    if (*got > 0) {
      if (Status s = frames_.feed({buffer_.data(), *got}); !s) {
        failure_ = s.error().message;  // an absurd length: the stream cannot be resynced
        connection_.shutdown();
        return s.error();
      }
      if (frames_.pop(payload)) return handOut(std::move(payload));
    }
    if (Clock::now() >= deadline) return std::optional<std::string>();
  }
}

std::optional<std::string> TcpAgentPort::handOut(std::string payload) {
  if (allowance_) --*allowance_;
  return payload;
}

void TcpAgentPort::close() {
  closed_ = true;
  queued_.clear();
  connection_.shutdown();
}

Result<std::vector<std::unique_ptr<protocol::AgentPort>>> connectAgentPorts(
    const Endpoint& endpoint, std::size_t count, std::chrono::milliseconds timeout) {
  std::vector<std::unique_ptr<protocol::AgentPort>> ports;
  for (std::size_t i = 0; i < count; ++i) {
    auto port = TcpAgentPort::connect(endpoint, timeout);
    if (!port) {
      return Error{"agent " + std::to_string(i + 1) + " of " + std::to_string(count) + ": " +
                   port.error().message};
    }
    ports.push_back(std::move(port).value());
  }
  return ports;
}

}  // namespace scorpius::cli
