#pragma once
// A blocking-with-timeouts TCP client connection: the live monitor source's transport.
// Every wait is bounded by poll(), so a server that goes silent can never hang the monitor.

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

#include "soccer/result.h"

namespace scorpius::cli {

struct Endpoint {
  std::string host = "127.0.0.1";
  int port = 3200;
  [[nodiscard]] std::string str() const { return host + ":" + std::to_string(port); }
};

// "HOST:PORT" (the last colon splits, so "[::1]:3100" keeps its brackets off); the error names
// `what` (the option) and the text.
Result<Endpoint> parseEndpoint(std::string_view text, std::string_view what);

class TcpConnection {
 public:
  TcpConnection() = default;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;
  TcpConnection(TcpConnection&& other) noexcept;
  TcpConnection& operator=(TcpConnection&& other) noexcept;
  ~TcpConnection();

  static Result<TcpConnection> connect(const Endpoint& endpoint, std::chrono::milliseconds timeout);

  // Reads what is available within `timeout`: the byte count, 0 on timeout, an error when the
  // peer closed the connection or the socket failed.
  Result<std::size_t> receive(char* buffer, std::size_t capacity,
                              std::chrono::milliseconds timeout);
  Status sendAll(std::string_view bytes);
  // Closes the socket now; receive() and sendAll() fail afterwards.
  void shutdown() { close(); }
  [[nodiscard]] bool isOpen() const { return fd_ >= 0; }
  [[nodiscard]] const Endpoint& endpoint() const { return endpoint_; }

 private:
  TcpConnection(int fd, Endpoint endpoint) : fd_(fd), endpoint_(std::move(endpoint)) {}
  void close();

  int fd_ = -1;
  Endpoint endpoint_;
};

}  // namespace scorpius::cli
