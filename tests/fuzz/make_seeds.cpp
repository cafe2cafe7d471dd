// fuzz_make_seeds FIXTURE_DIR OUT_DIR: the seed corpora of every fuzz target, made from the
// real rcssserver3d captures in shared/fixtures (scripts/fuzz runs it before fuzzing). Text
// targets get fixture messages verbatim; the RoboViz and trace targets get datagrams our
// encoders make from the positions in the monitor capture, since no fixture records them.

#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "protocol/capture_reader.h"
#include "protocol/monitor_decoder.h"
#include "protocol/roboviz_wire.h"
#include "protocol/trace_codec.h"

namespace {

namespace fs = std::filesystem;
namespace proto = scorpius::protocol;

void writeSeed(const fs::path& dir, const std::string& name, std::string_view bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

void writeSeed(const fs::path& dir, const std::string& name, const std::vector<std::uint8_t>& b) {
  writeSeed(dir, name, std::string_view(reinterpret_cast<const char*>(b.data()), b.size()));
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    out.push_back(text.substr(start, nl - start));
  }
  return out;
}

// "RECV\t<len>\t<payload>" lines of the agent captures, split by direction.
void agentSeeds(const fs::path& file, const fs::path& out, const std::string& tag, int every) {
  auto text = proto::readTextFile(file);
  if (!text) return;
  int n = 0;
  for (const std::string& line : lines(*text)) {
    const auto tab = line.rfind('\t');
    if (line.empty() || line[0] == '#' || tab == std::string::npos) continue;
    const std::string payload = line.substr(tab + 1);
    const bool recv = line.starts_with("RECV");
    if (!recv || n % every == 0) {
      const std::string name = tag + "-" + std::to_string(n);
      writeSeed(out / (recv ? "percept" : "effectors"), name, payload);
      if (payload.size() < 2048) writeSeed(out / "sexpr", name, payload);
    }
    ++n;
  }
}

std::string gzipText(const std::string& text) {
  std::vector<Bytef> out(compressBound(uLong(text.size())) + 64);
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = uInt(text.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  const std::string result(reinterpret_cast<const char*>(out.data()), z.total_out);
  deflateEnd(&z);
  return result;
}

// A full scene followed by deltas: what the monitor target decodes in order.
void monitorSeeds(const fs::path& fixtures, const fs::path& out,
                  std::vector<scorpius::Frame>& frames) {
  auto log = proto::readTextFile(fixtures / "rcssserver3d-sparkmonitor-sample.log");
  if (log) {
    const auto records = lines(*log);
    std::string excerpt;
    for (std::size_t i = 0; i < records.size() && i < 6; ++i) excerpt += records[i] + "\n";
    writeSeed(out / "monitor", "log-start", excerpt);
    writeSeed(out / "sparkmonitor_log", "plain", std::string(1, '\0') + excerpt);
    writeSeed(out / "sparkmonitor_log", "gzip-file", std::string(1, '\0') + gzipText(excerpt));
    writeSeed(out / "sparkmonitor_log", "to-gzip", std::string(1, '\1') + excerpt);
    writeSeed(out / "sexpr", "log-delta", records.size() > 2 ? records[2] : "");
  }
  for (const char* name :
       {"rcssserver3d-monitor-sample.txt", "rcssserver3d-sphere-kicks-monitor.txt"}) {
    auto capture = proto::readMonitorCapture(fixtures / name);
    if (!capture) continue;
    proto::MonitorDecoder decoder;
    std::string excerpt;
    for (std::size_t i = 0; i < capture->messages.size(); ++i) {
      const std::string& p = capture->messages[i].payload;
      if (decoder.decode(p) && decoder.hasScene()) frames.push_back(decoder.frame());
      if (i < 4) excerpt += p + "\n";
    }
    writeSeed(out / "monitor", std::string(name) + "-start", excerpt);
  }
}

std::vector<proto::RoboVizCommand> drawingsOf(const scorpius::Frame& f) {
  using namespace scorpius::protocol;
  std::vector<RoboVizCommand> c;
  const Eigen::Vector3d ball = f.ball.pos_m;
  c.push_back(RvShape{RvShapeKind::Circle,
                      {Eigen::Vector3d(ball.x(), ball.y(), 0)},
                      0.5,
                      2,
                      {255, 0, 0, 255},
                      "",
                      "ball.ring"});
  c.push_back(RvShape{RvShapeKind::Sphere, {ball}, 0.1, 0, {0, 255, 0, 255}, "", "ball.pos"});
  for (const scorpius::Player& p : f.players) {
    c.push_back(RvShape{RvShapeKind::Line, {ball, p.pos_m}, 0, 1, {0, 0, 255, 255}, "", "lines"});
    c.push_back(RvAgentAnnotation{p.id, {255, 255, 0}, "unum " + std::to_string(p.id.unum)});
  }
  c.push_back(RvShape{RvShapeKind::Polygon,
                      {ball, ball + Eigen::Vector3d(1, 0, 0), ball + Eigen::Vector3d(0, 1, 0)},
                      0,
                      0,
                      {10, 20, 30, 128},
                      "",
                      "area"});
  c.push_back(RvShape{RvShapeKind::Annotation, {ball}, 0, 0, {255, 255, 255, 255}, "ball", "text"});
  c.push_back(RvSwap{""});
  return c;
}

scorpius::DecisionTrace traceOf(const scorpius::Frame& f, const scorpius::Player& p) {
  scorpius::DecisionTrace t;
  t.player = p.id;
  t.cycle = static_cast<scorpius::Cycle>(f.index);
  t.time_s = f.game.time_s;
  t.action = "Position";
  t.reason = "ball at " + std::to_string(f.ball.pos_m.x());
  t.selfPos_m = p.pos_m.head<2>();
  t.ball = f.ball;
  t.ballPath_m = {f.ball.pos_m.head<2>(), f.ball.pos_m.head<2>() * 0.5};
  t.shoot.evaluated = true;
  t.shoot.targets.resize(2);
  t.pass.evaluated = true;
  t.pass.candidates.resize(1);
  t.pass.candidates[0].opponents.resize(1);
  t.strategy.firedRules = {"if Danger then Clear"};
  t.checks.push_back({"ballKnown", true, "seen"});
  t.skills.push_back({"GoTo", "Walk", 3});
  return t;
}

void binarySeeds(const std::vector<scorpius::Frame>& frames, const fs::path& out) {
  std::vector<std::uint8_t> file(proto::kTraceFileMagic.begin(), proto::kTraceFileMagic.end());
  for (std::size_t i = 0; i < frames.size(); i += 97) {
    const scorpius::Frame& f = frames[i];
    auto datagrams = proto::encodeRoboVizDatagrams(drawingsOf(f));
    if (datagrams && !datagrams->empty()) {
      writeSeed(out / "roboviz", "frame-" + std::to_string(i), datagrams->front());
    }
    if (f.players.empty()) continue;
    auto trace = proto::encodeTrace(traceOf(f, f.players.front()));
    if (!trace) continue;
    writeSeed(out / "trace", "frame-" + std::to_string(i), *trace);
    const auto n = static_cast<std::uint32_t>(trace->size());
    for (int b = 0; b < 4; ++b) file.push_back(static_cast<std::uint8_t>(n >> (8 * b)));
    file.insert(file.end(), trace->begin(), trace->end());
  }
  writeSeed(out / "trace", "file", file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_make_seeds FIXTURE_DIR OUT_DIR\n";
    return 2;
  }
  const fs::path fixtures = argv[1];
  const fs::path out = argv[2];
  agentSeeds(fixtures / "rcssserver3d-agent-sample.txt", out, "nao", 10);
  agentSeeds(fixtures / "rcssserver3d-sphereagent-sample.txt", out, "sphere", 5);
  std::vector<scorpius::Frame> frames;
  monitorSeeds(fixtures, out, frames);
  binarySeeds(frames, out);
  std::size_t count = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) count += e.is_regular_file();
  std::cout << "fuzz_make_seeds: " << count << " seeds in " << out.string() << "\n";
  return count > 0 ? 0 : 1;
}
