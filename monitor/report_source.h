#pragma once
// Where a report (snapshot, contact sheet) reads its frames: a recorded log or capture with an
// optional trace file, or an embedded match played from a seed. Both go through forEachFrame,
// the decoder path of replay and match. The embedded match is played without encoding its
// monitor stream until shortly before the first wanted time, so `snapshot --seed 7 --at 300`
// costs the simulation only.

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "monitor/embedded_match.h"
#include "monitor/render_loop.h"
#include "monitor/trace_receiver.h"
#include "soccer/result.h"

namespace scorpius::cli {

struct ReportSourceArgs {
  std::string log;     // LOG (a sparkmonitor.log, .gz or a fixture capture); empty with --seed
  std::string traces;  // decision traces of the log's match (scorpius match --traces)
  bool embedded = false;
  std::uint64_t seed = 1;
  std::string left = "scorpius";
  std::string right = "baseline";
  std::string profile;
  std::string assetDir;  // empty: defaultAssetDir()
};

// LOG, --traces, --seed, --left, --right, --profile. Call checkReportSource in the callback.
void addReportSourceOptions(CLI::App& cmd, ReportSourceArgs& args);
// Sets args.embedded from the parsed options; exactly one of LOG and --seed must be given.
Status checkReportSource(const CLI::App& cmd, ReportSourceArgs& args);

class ReportSource {
 public:
  // playUntil_s: how much game time an embedded match may play at most.
  static Result<std::unique_ptr<ReportSource>> open(const ReportSourceArgs& args,
                                                    double playUntil_s);
  // Hands every frame from game time `from_s` on to onFrame until it returns false or the source
  // ends. A log decodes the earlier frames too (deltas need them); an embedded match plays them
  // without a monitor stream.
  RunSummary scan(double from_s, const std::function<bool(const Frame&)>& onFrame,
                  std::ostream& log);
  // The decision traces that belong to `frame`, the frame onFrame got last.
  [[nodiscard]] std::vector<DecisionTrace> traces(const Frame& frame) const;
  // Passes kicked so far by the left and right team: known exactly in an embedded match only.
  [[nodiscard]] std::optional<std::array<int, 2>> passesKicked() const;
  [[nodiscard]] bool hasTraces() const { return match_ != nullptr || timeline_ != nullptr; }
  // "log.txt" or "seed 7, scorpius vs baseline": for captions and messages.
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  ReportSource() = default;
  Status fastForward(double from_s);

  std::string name_;
  std::unique_ptr<PayloadSource> payloads_;
  std::shared_ptr<TraceTimeline> timeline_;
  std::unique_ptr<EmbeddedMatch> match_;
};

// Per wanted time, the frame showing the game at that time: the last frame whose game time is
// at most t (+1 ms for float noise), so a clock that stands still gives its latest frame.
struct CapturedFrame {
  Frame frame;
  std::vector<DecisionTrace> traces;
};
struct Capture {
  std::vector<std::optional<CapturedFrame>> frames;  // one per wanted time; none before the first
  std::optional<double> firstTime_s;                 // of the frames seen, nullopt when none
  std::optional<double> lastTime_s;
  RunSummary summary;
};
// `times` ascending. Stops at the first frame after the last wanted time.
Capture captureAt(ReportSource& source, const std::vector<double>& times, std::ostream& log);

}  // namespace scorpius::cli
