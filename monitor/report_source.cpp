#include "monitor/report_source.h"

#include <limits>

#include "monitor/file_source.h"
#include "monitor/sim_setup.h"
#include "protocol/trace_codec.h"

namespace scorpius::cli {
namespace {

// Game time is printed with a few digits in logs ("6.75999"): frames within this of a wanted
// time count as at it.
constexpr double kTimeSlack_s = 1e-3;
// How much of an embedded match before the first wanted time is decoded (and a log's frames
// handed out): the wanted frame may be older than the time asked for.
constexpr double kLeadIn_s = 1.0;

Result<MatchConfig> embeddedConfig(const ReportSourceArgs& args, double playUntil_s) {
  return embeddedMatchConfig({.profile = args.profile,
                              .seed = args.seed,
                              .seconds = playUntil_s,
                              .left = args.left,
                              .right = args.right,
                              .assetDir = args.assetDir});
}

}  // namespace

void addReportSourceOptions(CLI::App& cmd, ReportSourceArgs& args) {
  cmd.add_option("log", args.log, "sparkmonitor.log, .log.gz or a fixture capture");
  cmd.add_option("--traces", args.traces,
                 "Decision-trace file of the log's match (scorpius match --traces) for overlays");
  cmd.add_option("--seed", args.seed, "Play an embedded match with this seed instead of a LOG");
  cmd.add_option("--left", args.left, "Embedded match: left team (as scorpius match --left)")
      ->capture_default_str();
  cmd.add_option("--right", args.right, "Embedded match: right team")->capture_default_str();
  cmd.add_option("--profile", args.profile, "Embedded match: server profile JSON");
}

Status checkReportSource(const CLI::App& cmd, ReportSourceArgs& args) {
  args.embedded = cmd.count("--seed") > 0;
  if (args.embedded == !args.log.empty()) {
    return Error{"give either a LOG file or --seed N (an embedded match), not both or neither"};
  }
  if (args.embedded && !args.traces.empty()) {
    return Error{"--traces goes with a LOG: an embedded match has its own traces"};
  }
  return Ok{};
}

Result<std::unique_ptr<ReportSource>> ReportSource::open(const ReportSourceArgs& args,
                                                         double playUntil_s) {
  std::unique_ptr<ReportSource> s(new ReportSource());
  if (args.embedded) {
    auto config = embeddedConfig(args, playUntil_s);
    if (!config) return config.error();
    auto match = EmbeddedMatch::create(*config);
    if (!match) return match.error();
    s->match_ = std::move(match).value();
    s->payloads_ = std::make_unique<EmbeddedMatchSource>(*s->match_);
    s->name_ = "seed " + std::to_string(args.seed) + ", " + args.left + " vs " + args.right;
    return s;
  }
  auto payloads = openFileSource(args.log);
  if (!payloads) return payloads.error();
  s->payloads_ = std::move(payloads).value();
  s->name_ = std::filesystem::path(args.log).filename().string();
  if (!args.traces.empty()) {
    auto traces = protocol::readTraceFile(args.traces);
    if (!traces) return Error{"--traces: " + traces.error().message};
    s->timeline_ = std::make_shared<TraceTimeline>();
    for (DecisionTrace& t : *traces) s->timeline_->add(std::move(t));
  }
  return s;
}

Status ReportSource::fastForward(double from_s) {
  if (!match_) return Ok{};
  while (!match_->finished() && match_->gameTime_s() < from_s) {
    if (Status s = match_->step(); !s) return s;
  }
  return Ok{};
}

RunSummary ReportSource::scan(double from_s, const std::function<bool(const Frame&)>& onFrame,
                              std::ostream& log) {
  if (Status s = fastForward(from_s); !s) {
    RunSummary failed;
    failed.fatal = s.error().message;
    return failed;
  }
  auto fromOn = [&](const Frame& f) {
    if (f.game.time_s < from_s) return true;
    if (!match_) return onFrame(f);
    Frame numbered = f;  // the decoder counts messages from the fast-forward on: name the cycle
    numbered.index = match_->state().cycle;
    return onFrame(numbered);
  };
  return forEachFrame(
      *payloads_, fromOn, [] { return false; }, log);
}

std::vector<DecisionTrace> ReportSource::traces(const Frame& frame) const {
  if (match_) {
    const auto left = match_->traces(Side::Left);
    const auto right = match_->traces(Side::Right);
    std::vector<DecisionTrace> all(left.begin(), left.end());
    all.insert(all.end(), right.begin(), right.end());
    return all;
  }
  if (timeline_) return timeline_->at(frame.game.time_s);
  return {};
}

std::optional<std::array<int, 2>> ReportSource::passesKicked() const {
  if (!match_) return std::nullopt;
  auto sum = [&](Side side) {
    int n = 0;
    for (int p : match_->stats().team(side).passes) n += p;
    return n;
  };
  return std::array<int, 2>{sum(Side::Left), sum(Side::Right)};
}

Capture captureAt(ReportSource& source, const std::vector<double>& times, std::ostream& log) {
  Capture cap;
  cap.frames.resize(times.size());
  if (times.empty()) return cap;
  // A frame is stored once, in the first slot whose time it does not exceed; slot j then takes
  // the latest frame stored in any slot up to j. That copies each frame's traces at most once.
  std::vector<std::uint64_t> stamp(times.size(), 0);
  std::uint64_t frames = 0;
  cap.summary = source.scan(
      times.front() - kLeadIn_s,
      [&](const Frame& f) {
        const double t = f.game.time_s;
        if (!cap.firstTime_s) cap.firstTime_s = t;
        cap.lastTime_s = t;
        if (t > times.back() + kTimeSlack_s) return false;
        std::size_t slot = 0;
        while (t > times[slot] + kTimeSlack_s) ++slot;
        cap.frames[slot] = CapturedFrame{f, source.traces(f)};
        stamp[slot] = ++frames;
        return true;
      },
      log);
  // Frames before the lead-in are not handed out, but the decoder saw them: the end of a source
  // that stops before the wanted times is its last decoded state.
  if (cap.summary.payloads > 0 && (!cap.lastTime_s || cap.summary.last.time_s > *cap.lastTime_s)) {
    cap.lastTime_s = cap.summary.last.time_s;
  }
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t latest = kNone;
  for (std::size_t j = 0; j < times.size(); ++j) {
    if (stamp[j] != 0 && (latest == kNone || stamp[j] > stamp[latest])) {
      latest = j;
    } else if (latest != kNone) {
      cap.frames[j] = cap.frames[latest];
    }
  }
  return cap;
}

}  // namespace scorpius::cli
