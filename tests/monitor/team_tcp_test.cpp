// Our team over TCP: the agent port's framing against the real server's recorded traffic, bounded
// waits when the server is absent or vanishes, one team per process against `scorpius serve`,
// and `match --connect`, which must give the embedded match of the same seed.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <sstream>
#include <thread>

#include "agent/team/team.h"
#include "monitor/handshake_port.h"
#include "monitor/sim_setup.h"
#include "monitor/tcp_agent_port.h"
#include "monitor/trace_receiver.h"
#include "protocol/agent_perceptors.h"
#include "protocol/trace_codec.h"
#include "sim/match_server.h"
#include "test_helpers.h"

extern char** environ;

namespace scorpius::cli {
namespace {

using namespace std::chrono_literals;

// A listening TCP socket on a free loopback port, for a hand-played server side.
struct Listener {
  int fd = -1;
  int port = 0;
  Listener() {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    // On any failure the port stays 0: a team told to connect there fails, and its test with it.
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      return;
    }
    port = ntohs(a.sin_port);
  }
  ~Listener() { ::close(fd); }
  int accept() const { return ::accept(fd, nullptr, nullptr); }
};

std::string header(std::size_t n) {
  return {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8),
          static_cast<char>(n)};
}

struct Recorded {
  std::size_t length = 0;
  std::string payload;
};

// The RECV lines of the real 0.7.3 sphere-agent capture: declared length and message.
std::vector<Recorded> recordedPercepts() {
  std::ifstream in(test::fixture("rcssserver3d-sphereagent-sample.txt"));
  std::vector<Recorded> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("RECV\t", 0) != 0) continue;
    const auto tab = line.find('\t', 5);
    out.push_back({std::stoul(line.substr(5, tab - 5)), line.substr(tab + 1)});
  }
  return out;
}

TEST(TcpAgentPort, ReadsTheRealServersFramedPerceptsInArbitraryPieces) {
  const auto percepts = recordedPercepts();
  ASSERT_EQ(percepts.size(), 150u);  // fixtures README section 4.1
  Listener server;
  auto port = TcpAgentPort::connect({"127.0.0.1", server.port}, 2s);
  ASSERT_TRUE(port) << port.error().message;
  const int peer = server.accept();
  ASSERT_GE(peer, 0);
  // The capture's SEND line: "(init (unum 5)(teamname Sphere))" is 32 bytes on the wire.
  ASSERT_TRUE((*port)->send("(init (unum 5)(teamname Sphere))"));
  char sent[36];
  ASSERT_EQ(::recv(peer, sent, sizeof sent, MSG_WAITALL), 36);
  EXPECT_EQ(std::string(sent, 4), header(32));
  std::string stream;
  for (const Recorded& r : percepts) stream += header(r.payload.size()) + r.payload;
  for (std::size_t at = 0; at < stream.size(); at += 7) {  // 7-byte pieces split every header
    ASSERT_EQ(::send(peer, stream.data() + at, std::min<std::size_t>(7, stream.size() - at), 0),
              static_cast<ssize_t>(std::min<std::size_t>(7, stream.size() - at)));
  }
  std::vector<std::string> got;
  while (got.size() < percepts.size()) {
    auto m = (*port)->receive(2s);
    ASSERT_TRUE(m) << m.error().message;
    ASSERT_TRUE(m->has_value()) << "timed out after " << got.size();
    got.push_back(std::move(**m));
  }
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].size(), percepts[i].length) << i;  // the capture's own length column
  }
  // Message 3 is the GS that names us: (GS (unum 5) (team left) ...).
  auto gs = protocol::parsePercept(got[2], "recv 3");
  ASSERT_TRUE(gs) << gs.error().message;
  ASSERT_TRUE(gs->gameState && gs->gameState->unum);
  EXPECT_EQ(*gs->gameState->unum, 5);
  EXPECT_EQ(gs->gameState->team, Side::Left);
  ::close(peer);
}

TEST(TcpAgentPort, AbsentVanishedAndBrokenServersEndInOneLineNamingHostAndPort) {
  int closedPort = 0;
  {
    Listener gone;
    closedPort = gone.port;
  }
  auto refused = TcpAgentPort::connect({"127.0.0.1", closedPort}, 1s);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("127.0.0.1:" + std::to_string(closedPort)),
            std::string::npos)
      << refused.error().message;

  Listener server;
  const std::string where = "127.0.0.1:" + std::to_string(server.port);
  auto port = TcpAgentPort::connect({"127.0.0.1", server.port}, 2s);
  ASSERT_TRUE(port);
  int peer = server.accept();
  auto silent = (*port)->receive(50ms);  // silence is not an error, only nothing
  ASSERT_TRUE(silent);
  EXPECT_FALSE(silent->has_value());
  ::close(peer);
  const auto before = std::chrono::steady_clock::now();
  auto vanished = (*port)->receive(5s);
  EXPECT_LT(std::chrono::steady_clock::now() - before, 4s);  // the close ends the wait
  ASSERT_FALSE(vanished);
  EXPECT_NE(vanished.error().message.find(where), std::string::npos) << vanished.error().message;
  EXPECT_FALSE((*port)->send("(syn)"));

  auto broken = TcpAgentPort::connect({"127.0.0.1", server.port}, 2s);
  ASSERT_TRUE(broken);
  peer = server.accept();
  const std::string absurd = "\xff\xff\xff\xff(time";  // a 4 GiB length: no resync possible
  ASSERT_EQ(::send(peer, absurd.data(), absurd.size(), 0), static_cast<ssize_t>(absurd.size()));
  auto refusedFrame = (*broken)->receive(2s);
  ASSERT_FALSE(refusedFrame);
  EXPECT_NE(refusedFrame.error().message.find(where), std::string::npos)
      << refusedFrame.error().message;
  ::close(peer);
}

// A hand-stepped embedded server on a free port: a team over TCP ports plays its handshake.
TEST(TcpAgentPort, ATeamOverTcpGetsItsNumbersAndSideFromOurServer) {
  sim::MatchServerConfig quiet;
  quiet.log = [](const std::string&) {};
  sim::MatchServer server(simParamsFor("").value(), 3, quiet);
  ASSERT_TRUE(server.listen("127.0.0.1", 0));
  const Endpoint at{"127.0.0.1", server.tcpPort()};
  auto ports = connectAgentPorts(at, 2, 2s);
  ASSERT_TRUE(ports) << ports.error().message;
  ports->push_back(std::make_unique<HandshakePort>(TcpAgentPort::connect(at, 2s).value(),
                                                   HandshakeRewrite{"rsg/agent/sphere.rsg", 9}));
  agent::TeamConfig config = agent::scorpiusTeam("Tcp", SCORPIUS_ASSET_DIR);
  config.pollTimeout = 5ms;
  auto team = agent::Team::create(config, std::move(ports).value());
  ASSERT_TRUE(team) << team.error().message;
  for (int cycle = 0; cycle < 20 && !(*team)->ready(); ++cycle) {
    ASSERT_TRUE((*team)->step());
    server.runCycle();
  }
  ASSERT_TRUE((*team)->ready());
  EXPECT_EQ((*team)->side(), Side::Left);
  EXPECT_EQ((*team)->worldOf(0).self.unum, 1);
  EXPECT_EQ((*team)->worldOf(1).self.unum, 2);
  EXPECT_EQ((*team)->worldOf(2).self.unum, 9);  // --unum 9: the server gave number 9
  EXPECT_EQ(server.connectedAgents(), 3u);
}

// --- the scorpius binary: serve in a child process, team and match --connect against it ---

// `scorpius serve` on free ports; stopped with SIGTERM (its clean shutdown) at the end.
class ServeProcess {
 public:
  explicit ServeProcess(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {SCORPIUS_EXE,     "serve", "--agent-port", "0",
                                     "--monitor-port", "0",     "--fast"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int out[2];
    if (::pipe(out) != 0) return;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    if (posix_spawn(&pid_, SCORPIUS_EXE, &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    ::close(out[1]);
    out_ = out[0];
    readPorts();
  }
  ~ServeProcess() {
    stop();
    if (out_ >= 0) ::close(out_);
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  [[nodiscard]] int agentPort() const { return agentPort_; }

 private:
  // "scorpius serve: agents on 127.0.0.1:P, monitors on 127.0.0.1:Q, seed N"
  void readPorts() {
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    char c = 0;
    while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      if (::read(out_, &c, 1) != 1) break;
      line += c;
    }
    const auto at = line.find("agents on 127.0.0.1:");
    if (at != std::string::npos) agentPort_ = std::stoi(line.substr(at + 20));
  }
  pid_t pid_ = -1;
  int out_ = -1;
  int agentPort_ = 0;
};

using scorpius::test::CliRun;
CliRun scorpius(const std::string& args) {
  return scorpius::test::runScorpius(args);
}

nlohmann::json readJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

// What a client cannot know: kicks, shots, passes and possession are counted from the
// server's events (touches, last touch), which are not on the agent wire. The server's log
// stands in for them: it holds every state they are computed from.
nlohmann::json withoutServerEvents(nlohmann::json result) {
  for (const char* side : {"left", "right"}) {
    for (const char* key : {"kicks", "shots", "passes", "possession"}) result[side].erase(key);
  }
  return result;
}

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(MatchConnect, OverTcpToServeItIsTheEmbeddedMatchOfTheSameSeed) {
  const auto dir = test::scratchDir("match_connect");
  ServeProcess serve({"--seed", "11", "--log", (dir / "serve.log").string()});
  ASSERT_GT(serve.agentPort(), 0) << "serve did not start";
  const std::string common = " --seed 11 --seconds 6 --left scorpius --right baseline";
  const CliRun tcp = scorpius("match --connect 127.0.0.1:" + std::to_string(serve.agentPort()) +
                              common + " --result-json " + (dir / "tcp.json").string() +
                              " --traces " + (dir / "tcp.traces").string());
  ASSERT_EQ(tcp.exitCode, 0) << tcp.output;
  serve.stop();  // closes its log
  const CliRun local = scorpius(
      "match --no-render" + common + " --result-json " + (dir / "local.json").string() + " --log " +
      (dir / "local.log").string() + " --traces " + (dir / "local.traces").string());
  ASSERT_EQ(local.exitCode, 0) << local.output;
  auto a = readJson(dir / "tcp.json");
  const auto b = readJson(dir / "local.json");
  ASSERT_FALSE(a.is_discarded());
  ASSERT_FALSE(b.is_discarded());
  EXPECT_EQ(a["server"], "127.0.0.1:" + std::to_string(serve.agentPort()));
  a.erase("server");
  // Everything else is equal to the last bit: score, game time, cycles and every player's
  // strategy in every cycle (the shares are the fingerprint of ~3000 decisions per team).
  EXPECT_EQ(a, withoutServerEvents(b)) << a.dump(1) << "\n" << b.dump(1);
  EXPECT_GE(a["game_time_s"].get<double>(), 6.0);
  EXPECT_GT(b["left"]["strategy_share"]["Attack"].get<double>(), 0.0);
  EXPECT_GT(b["left"]["kicks"].get<int>() + b["right"]["kicks"].get<int>(), 0);
  // The same decisions written to the same trace records, byte for byte.
  const std::string tcpTraces = fileBytes(dir / "tcp.traces");
  EXPECT_FALSE(tcpTraces.empty());
  EXPECT_TRUE(tcpTraces == fileBytes(dir / "local.traces"));
  // The server's log starts with the embedded match's log, byte for byte; it goes on after
  // our agents left (serve runs until stopped).
  const std::string served = fileBytes(dir / "serve.log");
  const std::string embedded = fileBytes(dir / "local.log");
  ASSERT_GT(embedded.size(), 100000u);
  ASSERT_GE(served.size(), embedded.size());
  EXPECT_TRUE(served.compare(0, embedded.size(), embedded) == 0);
}

TEST(TeamCommand, PlaysAgainstServeAndSendsTracesOverUdpAndToAFile) {
  const auto dir = test::scratchDir("team_command");
  ServeProcess serve({"--seed", "4"});
  ASSERT_GT(serve.agentPort(), 0) << "serve did not start";
  TraceReceiver traces = TraceReceiver::open({"127.0.0.1", 0}).value();
  RoboVizReceiver roboviz = RoboVizReceiver::open({"127.0.0.1", 0}).value();
  const std::string args = "team --port " + std::to_string(serve.agentPort()) +
                           " --team baseline --players 3 --seconds 1 --traces-port " +
                           std::to_string(traces.port()) + " --traces " +
                           (dir / "team.traces").string() +
                           " --roboviz 127.0.0.1:" + std::to_string(roboviz.port());
  auto run = std::async(std::launch::async, [&] { return scorpius(args); });
  std::vector<DecisionTrace> got;
  while (run.wait_for(5ms) != std::future_status::ready) {
    auto polled = traces.poll();
    ASSERT_TRUE(polled);
    got.insert(got.end(), polled->begin(), polled->end());
    ASSERT_TRUE(roboviz.poll());
  }
  auto polled = traces.poll();
  got.insert(got.end(), polled->begin(), polled->end());
  ASSERT_TRUE(roboviz.poll());
  const CliRun r = run.get();
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("3 players on 127.0.0.1:"), std::string::npos) << r.output;
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(traces.counters().dropped, 0u);
  for (const DecisionTrace& t : got) {
    EXPECT_EQ(t.player.side, Side::Left);
    EXPECT_GE(t.player.unum, 1);
    EXPECT_LE(t.player.unum, 3);
  }
  auto file = protocol::readTraceFile(dir / "team.traces");
  ASSERT_TRUE(file) << file.error().message;
  ASSERT_FALSE(file->empty());
  for (const DecisionTrace& t : *file) EXPECT_EQ(t.cycle % 10, 0);
  EXPECT_EQ(roboviz.counters().droppedDatagrams, 0u);
  const auto visible = roboviz.sets().visible();
  EXPECT_FALSE(visible.shapes.empty());
  EXPECT_EQ(visible.agentAnnotations.size(), 3u);
}

TEST(TeamCommand, NoServerIsOneLineNamingItAndExitOne) {
  int closedPort = 0;
  {
    Listener gone;
    closedPort = gone.port;
  }
  const CliRun r = scorpius("team --port " + std::to_string(closedPort) + " --connect-timeout 1");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("127.0.0.1:" + std::to_string(closedPort)), std::string::npos)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1);
}

// --profile: the real 0.7.3 sphere profile makes each agent ask a stock server for the project's
// scene by its absolute path (simulation.md section 8), as its first message on the wire.
TEST(TeamCommand, AProfileGivesTheAbsoluteSceneOfItsBody) {
  Listener server;
  const std::string profile =
      std::string(SCORPIUS_SOURCE_DIR) + "/assets/profiles/rcssserver3d-0.7.3-sphere.json";
  auto run = std::async(std::launch::async, [&] {
    return scorpius("team --players 1 --silence 1 --port " + std::to_string(server.port) +
                    " --profile " + profile);
  });
  const int peer = server.accept();
  ASSERT_GE(peer, 0);
  char head[4];
  ASSERT_EQ(::recv(peer, head, sizeof head, MSG_WAITALL), 4);
  const std::size_t n = (std::size_t{static_cast<unsigned char>(head[0])} << 24) |
                        (std::size_t{static_cast<unsigned char>(head[1])} << 16) |
                        (std::size_t{static_cast<unsigned char>(head[2])} << 8) |
                        static_cast<unsigned char>(head[3]);
  ASSERT_LT(n, 4096u);
  std::string first(n, '\0');
  ASSERT_EQ(::recv(peer, first.data(), n, MSG_WAITALL), static_cast<ssize_t>(n));
  ::close(peer);
  const CliRun r = run.get();
  EXPECT_EQ(r.exitCode, 1) << r.output;  // the server went away
  const auto scene = std::filesystem::absolute(std::string(SCORPIUS_SOURCE_DIR) +
                                               "/assets/scenes/sphere-agent.rsg");
  ASSERT_TRUE(std::filesystem::exists(scene));
  EXPECT_EQ(first.rfind("(scene " + scene.string() + ")", 0), 0u) << first;
}

TEST(TeamCommand, ABadProfileIsOneLineNamingTheFileAndKeyAndExitTwo) {
  const auto dir = test::scratchDir("team_profile");
  std::string json = fileBytes(std::string(SCORPIUS_SOURCE_DIR) +
                               "/assets/profiles/rcssserver3d-0.7.3-sphere.json");
  const auto at = json.find("\"steps\": 10");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 11, "\"steps\": \"ten\"");
  const auto bad = dir / "bad-profile.json";
  std::ofstream(bad) << json;
  for (const std::string& file : {bad.string(), (dir / "missing.json").string()}) {
    const CliRun r = scorpius("team --port 1 --profile " + file);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("--profile: " + file), std::string::npos) << r.output;
  }
  EXPECT_NE(scorpius("team --port 1 --profile " + bad.string()).output.find("kick.steps"),
            std::string::npos);
}

}  // namespace
}  // namespace scorpius::cli
