#pragma once
// A tiny monitor server for tests: it listens on 127.0.0.1, accepts one client per session and
// sends it real fixture payloads with the SimSpark framing. A session can stop in the middle of
// a message and the whole server can vanish and come back on the same port, which is how a
// real rcssserver3d restart looks to a monitor.

#include <string>
#include <thread>
#include <vector>

namespace scorpius::test {

struct ServerSession {
  std::vector<std::string> payloads;  // sent whole, in order
  std::size_t cutLastAfterBytes = 0;  // > 0: then send only this many bytes of one more frame
  std::string cutPayload;             // the frame that is cut
  int gapBeforeReturn_ms = 0;         // the port stays closed this long after the session
};

class FixtureServer {
 public:
  FixtureServer();
  ~FixtureServer();
  FixtureServer(const FixtureServer&) = delete;
  FixtureServer& operator=(const FixtureServer&) = delete;

  [[nodiscard]] int port() const { return port_; }
  // Runs the sessions one after the other on a thread; each closes its listening socket at the
  // end and the next one binds the same port again.
  void serve(std::vector<ServerSession> sessions);
  void join();
  // Bytes the server received from the client (monitor commands), all sessions.
  [[nodiscard]] std::string received() const;

 private:
  void runSession(const ServerSession& s);
  void collect(int client, int wait_ms);
  int listenFd_ = -1;
  int port_ = 0;
  std::thread thread_;
  std::string received_;
};

}  // namespace scorpius::test
