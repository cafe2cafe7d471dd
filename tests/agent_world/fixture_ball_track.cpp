#include "tests/agent_world/fixture_ball_track.h"

#include <cmath>
#include <filesystem>

#include "protocol/capture_reader.h"
#include "protocol/monitor_decoder.h"
#include "protocol/sparkmonitor_log.h"

namespace scorpius {
namespace {

Status addSample(protocol::MonitorDecoder& d, std::string_view payload, std::uint64_t index,
                 std::vector<BallSample>& out) {
  if (Status s = d.decode(payload); !s) return s;
  if (!d.hasScene()) return Ok{};
  out.push_back({index, d.game().time_s, d.frame().ball.pos_m});
  return Ok{};
}

}  // namespace

Result<std::vector<BallSample>> readFixtureBallTrack(const std::string& fixtureName) {
  const std::filesystem::path path = std::filesystem::path(SCORPIUS_FIXTURE_DIR) / fixtureName;
  std::vector<BallSample> out;
  protocol::MonitorDecoder decoder;
  if (path.extension() == ".log") {
    auto reader = protocol::SparkMonitorLogReader::open(path);
    if (!reader) return reader.error();
    protocol::LogRecord rec;
    for (std::uint64_t i = 0;; ++i) {
      auto more = reader->next(rec);
      if (!more) return more.error();
      if (!*more) break;
      if (Status s = addSample(decoder, rec.payload, i, out); !s) return s.error();
    }
    return out;
  }
  auto capture = protocol::readMonitorCapture(path);
  if (!capture) return capture.error();
  for (const auto& m : capture->messages) {
    if (Status s = addSample(decoder, m.payload, m.index, out); !s) return s.error();
  }
  return out;
}

std::vector<BallSample> samplesBetween(const std::vector<BallSample>& track, std::uint64_t first,
                                       std::uint64_t last) {
  std::vector<BallSample> out;
  for (const auto& s : track) {
    if (s.index < first || s.index > last) continue;
    if (!out.empty() && (s.pos_m - out.back().pos_m).norm() < 1e-9) continue;
    out.push_back(s);
  }
  return out;
}

double fitRollingDecay(const std::vector<BallSample>& samples, std::size_t skip) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = skip + 1; i < samples.size(); ++i) {
    const double dt = samples[i].time_s - samples[i - 1].time_s;
    const double v = (samples[i].pos_m - samples[i - 1].pos_m).head<2>().norm() / dt;
    if (dt <= 0.0 || v <= 0.0) continue;
    const double t = 0.5 * (samples[i].time_s + samples[i - 1].time_s);
    const double y = std::log(v);
    n += 1;
    st += t;
    sy += y;
    stt += t * t;
    sty += t * y;
  }
  return -(n * sty - st * sy) / (n * stt - st * st);
}

BallState stateAt(const std::vector<BallSample>& samples, std::size_t i) {
  BallState s;
  s.pos_m = samples[i].pos_m;
  const auto& a = samples[i == 0 ? 0 : i - 1];
  const auto& b = samples[std::min(i + 1, samples.size() - 1)];
  if (b.time_s > a.time_s) s.vel_mps = (b.pos_m - a.pos_m) / (b.time_s - a.time_s);
  return s;
}

}  // namespace scorpius
