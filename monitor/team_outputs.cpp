#include "monitor/team_outputs.h"

namespace scorpius::cli {

Result<TeamOutputs> TeamOutputs::open(const TeamOutputOptions& options) {
  TeamOutputs out;
  out.options_ = options;
  if (options.traces) {
    auto sender = TraceSender::open(*options.traces);
    if (!sender) return sender.error();
    out.traces_.emplace(std::move(sender).value());
  }
  if (!options.traceFile.empty()) {
    auto file = protocol::TraceFileWriter::open(options.traceFile);
    if (!file) return Error{"--traces: " + file.error().message};
    out.file_.emplace(std::move(file).value());
  }
  if (options.roboviz) {
    auto emitter = RoboVizEmitter::open(*options.roboviz, options.robovizLimit);
    if (!emitter) return emitter.error();
    out.roboviz_.emplace(std::move(emitter).value());
  }
  return out;
}

Status TeamOutputs::publish(std::span<const DecisionTrace> traces, std::int64_t cycle) {
  if (traces_) {
    for (const DecisionTrace& t : traces) traces_->send(t);
  }
  if (roboviz_) roboviz_->emit(traces);
  if (file_ && options_.fileEveryCycles > 0 && cycle % options_.fileEveryCycles == 0) {
    for (const DecisionTrace& t : traces) {
      if (Status s = file_->write(t); !s) return s;
      ++fileRecords_;
    }
  }
  return Ok{};
}

Status TeamOutputs::close() {
  if (!file_) return Ok{};
  Status s = file_->flush();
  file_.reset();
  return s;
}

std::string TeamOutputs::summary() const {
  std::string out;
  if (traces_) {
    const auto& c = traces_->counters();
    out += "  traces to " + traces_->target().str() + ": " + std::to_string(c.datagrams) +
           " datagrams (" + std::to_string(c.trimmed) + " trimmed, " +
           std::to_string(c.failed + c.unencodable) + " dropped)\n";
    if (!traces_->firstError().empty()) out += "    first drop: " + traces_->firstError() + "\n";
  }
  if (!options_.traceFile.empty()) {
    out +=
        "  trace file " + options_.traceFile + ": " + std::to_string(fileRecords_) + " records\n";
  }
  if (roboviz_) out += roboVizSummary(*roboviz_);
  return out;
}

}  // namespace scorpius::cli
