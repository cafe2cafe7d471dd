// In-process and TCP agent connections (agent_connection.h).

#include "sim/agent_connection.h"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "protocol/wire_image.h"

namespace scorpius::sim {

void Doorbell::ring() {
  {
    std::lock_guard lock(mutex_);
    ++count_;
  }
  cv_.notify_all();
}

std::uint64_t Doorbell::waitFor(std::uint64_t seen, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, timeout, [&] { return count_ != seen; });
  return count_;
}

std::uint64_t Doorbell::count() {
  std::lock_guard lock(mutex_);
  return count_;
}

bool AgentConnection::deliverPercept(const protocol::Percept& percept, std::string& scratch) {
  scratch.clear();
  protocol::appendPercept(scratch, percept);
  return deliver(scratch);
}

namespace {

// One perceptor message on its way to an in-process agent: text, or the server's percept.
struct ToAgent {
  std::string text;
  protocol::Percept percept;
  bool typed = false;
};

// The queues shared by both ends of an in-process connection.
struct Channel {
  std::mutex mutex;
  std::condition_variable toAgentReady;
  std::deque<ArrivedMessage> toServer;
  std::deque<ToAgent> toAgent;
  bool agentClosed = false, serverClosed = false;
  std::string reason;
  std::shared_ptr<Doorbell> doorbell;
  std::size_t maxMessageBytes = 0;
  // Percepts the agent gave back (AgentPort::recycle), their visions apart: a vision comes
  // every few cycles, so a percept without one must not free the lists of the next one.
  std::vector<protocol::Percept> spare;
  std::vector<protocol::Vision> spareVisions;
};

// A recycled percept holds this many at most: one in the queue, one being read, one spare.
constexpr std::size_t kMaxSpare = 3;

// dst = src, written into dst's storage and a spare vision's (a copy that reuses their
// vectors' capacity allocates nothing once the lists have reached their usual sizes).
void assignReusing(protocol::Percept& dst, const protocol::Percept& src, Channel& c) {
  dst.serverTime_s = src.serverTime_s;
  dst.gameState = src.gameState;
  dst.heard = src.heard;
  dst.agentState = src.agentState;
  dst.otherPerceptors = src.otherPerceptors;
  if (!src.vision) {
    dst.vision.reset();
    return;
  }
  if (!dst.vision && !c.spareVisions.empty()) {
    dst.vision.emplace(std::move(c.spareVisions.back()));
    c.spareVisions.pop_back();
  }
  if (dst.vision) {
    *dst.vision = *src.vision;
  } else {
    dst.vision = src.vision;
  }
}

class InProcessPort final : public protocol::AgentPort {
 public:
  explicit InProcessPort(std::shared_ptr<Channel> c) : c_(std::move(c)) {}
  ~InProcessPort() override { close(); }

  Status send(std::string_view effectors) override {
    return push(ArrivedMessage{std::string(effectors), {}, false});
  }
  // The commands go across as they are; the server takes their wire image (wire_image.h).
  Status sendEffectors(std::vector<protocol::Effector> commands) override {
    return push(ArrivedMessage{{}, std::move(commands), true});
  }

  Result<std::optional<std::string>> receive(std::chrono::milliseconds timeout) override {
    auto got = pop(timeout);
    if (!got) return got.error();
    if (!got.value()) return std::optional<std::string>();
    ToAgent& m = *got.value();
    return std::optional<std::string>(m.typed ? protocol::writePercept(m.percept)
                                              : std::move(m.text));
  }

  // A percept the server handed across is read as its text would be: its wire image, or the
  // text itself for the rare percept without one.
  Result<std::optional<protocol::Percept>> receivePercept(std::chrono::milliseconds timeout,
                                                          std::string_view source) override {
    auto got = pop(timeout);
    if (!got) return got.error();
    if (!got.value()) return std::optional<protocol::Percept>();
    ToAgent& m = *got.value();
    if (m.typed && protocol::toWireImage(m.percept)) {
      return std::optional<protocol::Percept>(std::move(m.percept));
    }
    auto parsed =
        protocol::parsePercept(m.typed ? protocol::writePercept(m.percept) : m.text, source);
    if (!parsed) return parsed.error();
    return std::optional<protocol::Percept>(std::move(parsed.value()));
  }

  void recycle(protocol::Percept&& spent) override {
    std::lock_guard lock(c_->mutex);
    if (spent.vision && c_->spareVisions.size() < kMaxSpare) {
      c_->spareVisions.push_back(std::move(*spent.vision));
    }
    spent.vision.reset();
    if (c_->spare.size() < kMaxSpare) c_->spare.push_back(std::move(spent));
  }

  void close() override {
    {
      std::lock_guard lock(c_->mutex);
      c_->agentClosed = true;
    }
    c_->doorbell->ring();
  }

 private:
  Status push(ArrivedMessage m) {
    {
      std::lock_guard lock(c_->mutex);
      if (c_->serverClosed)
        return Error{"in-process agent port: closed by the server: " + c_->reason};
      if (c_->agentClosed) return Error{"in-process agent port: closed"};
      c_->toServer.push_back(std::move(m));
    }
    c_->doorbell->ring();
    return Ok{};
  }

  // The next message for the agent (nullopt when none came in time), or the close reason.
  Result<std::optional<ToAgent>> pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(c_->mutex);
    if (timeout.count() > 0) {  // a zero timeout only looks: no futex call
      c_->toAgentReady.wait_for(lock, timeout,
                                [&] { return !c_->toAgent.empty() || c_->serverClosed; });
    }
    if (!c_->toAgent.empty()) {
      ToAgent m = std::move(c_->toAgent.front());
      c_->toAgent.pop_front();
      return std::optional<ToAgent>(std::move(m));
    }
    if (c_->serverClosed)
      return Error{"in-process agent port: closed by the server: " + c_->reason};
    return std::optional<ToAgent>();
  }

  std::shared_ptr<Channel> c_;
};

class InProcessConnection final : public AgentConnection {
 public:
  InProcessConnection(std::shared_ptr<Channel> c, int id) : c_(std::move(c)), id_(id) {}
  ~InProcessConnection() override { close("server shut down"); }

  bool poll(std::deque<ArrivedMessage>& inbox) override {
    std::lock_guard lock(c_->mutex);
    while (!c_->toServer.empty()) {
      inbox.push_back(std::move(c_->toServer.front()));
      c_->toServer.pop_front();
    }
    if (c_->agentClosed) closeReason_ = "the agent closed its port";
    return !c_->agentClosed && !c_->serverClosed;
  }
  bool deliver(const std::string& message) override { return push(ToAgent{message, {}, false}); }
  // The percept itself, copied (the server reuses its storage next cycle) into storage the
  // agent gave back.
  bool deliverPercept(const protocol::Percept& percept, std::string&) override {
    {
      std::lock_guard lock(c_->mutex);
      if (c_->agentClosed || c_->serverClosed) return false;
      ToAgent& m = c_->toAgent.emplace_back();
      m.typed = true;
      if (!c_->spare.empty()) {
        m.percept = std::move(c_->spare.back());
        c_->spare.pop_back();
      }
      assignReusing(m.percept, percept, *c_);
    }
    c_->toAgentReady.notify_all();
    return true;
  }
  void close(const std::string& reason) override {
    {
      std::lock_guard lock(c_->mutex);
      if (c_->serverClosed) return;
      c_->serverClosed = true;
      c_->reason = reason;
    }
    closeReason_ = reason;
    c_->toAgentReady.notify_all();
  }
  std::string describe() const override { return "in-process #" + std::to_string(id_); }

 private:
  bool push(ToAgent m) {
    {
      std::lock_guard lock(c_->mutex);
      if (c_->agentClosed || c_->serverClosed) return false;
      c_->toAgent.push_back(std::move(m));
    }
    c_->toAgentReady.notify_all();
    return true;
  }

  std::shared_ptr<Channel> c_;
  int id_;
};

class TcpConnection final : public AgentConnection {
 public:
  TcpConnection(int fd, std::string peer, std::size_t maxBytes)
      : fd_(fd), peer_(std::move(peer)), frames_(maxBytes, "tcp " + peer_) {}
  ~TcpConnection() override { close("server shut down"); }

  bool poll(std::deque<ArrivedMessage>& inbox) override {
    if (fd_ < 0) return false;
    char buf[16384];
    // A flooding peer could keep the socket readable forever: read at most this much per poll
    // and leave the rest in the kernel, so the server gets to count (and drop) the flood.
    std::size_t budget = kMaxReadPerPoll;
    while (budget > 0) {
      const ssize_t n = ::recv(fd_, buf, std::min(sizeof buf, budget), MSG_DONTWAIT);
      if (n > 0) {
        budget -= static_cast<std::size_t>(n);
        if (auto st = frames_.feed({buf, static_cast<std::size_t>(n)}); !st) {
          closeReason_ = st.error().message;  // the assembler fails only on an oversized length
          oversized_ = true;
          return false;
        }
        continue;
      }
      if (n == 0) {
        closeReason_ = "the peer closed the connection";
        return false;
      }
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      closeReason_ = "recv failed";
      return false;
    }
    std::string payload;
    while (frames_.pop(payload)) inbox.push_back({std::move(payload), {}, false});
    return flush();
  }

  bool deliver(const std::string& message) override {
    if (fd_ < 0) return false;
    (void)protocol::appendFrame(pending_, message);
    if (pending_.size() > kMaxPendingBytes) {
      closeReason_ = "the agent does not read its perceptors";
      return false;
    }
    return flush();
  }

  void close(const std::string& reason) override {
    if (fd_ < 0) return;
    ::close(fd_);
    fd_ = -1;
    if (closeReason_.empty()) closeReason_ = reason;
  }
  std::string describe() const override { return "tcp " + peer_; }
  int socket() const override { return fd_; }

 private:
  static constexpr std::size_t kMaxPendingBytes = 1 << 20;
  static constexpr std::size_t kMaxReadPerPoll = 1 << 20;

  bool flush() {
    while (!pending_.empty()) {
      const ssize_t n = ::send(fd_, pending_.data(), pending_.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n > 0) {
        pending_.erase(0, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
      closeReason_ = "send failed";
      return false;
    }
    return true;
  }

  int fd_;
  std::string peer_;
  protocol::FrameAssembler frames_;
  std::string pending_;
};

}  // namespace

InProcessPair makeInProcessPair(std::shared_ptr<Doorbell> doorbell, int id,
                                std::size_t maxMessageBytes) {
  auto c = std::make_shared<Channel>();
  c->doorbell = std::move(doorbell);
  c->maxMessageBytes = maxMessageBytes;
  return {std::make_unique<InProcessConnection>(c, id), std::make_unique<InProcessPort>(c)};
}

std::unique_ptr<AgentConnection> makeTcpConnection(int fd, std::string peer,
                                                   std::size_t maxMessageBytes) {
  return std::make_unique<TcpConnection>(fd, std::move(peer), maxMessageBytes);
}

}  // namespace scorpius::sim
