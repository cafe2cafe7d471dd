// `scorpius dump FILE|--host H`: the parsed frames as JSON lines (time, half, play mode, scores,
// team names, ball, every robot's side, unum, type, torso position and heading).

#include <fstream>
#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/file_source.h"
#include "monitor/frame_json.h"
#include "monitor/frame_selection.h"
#include "monitor/live_source.h"
#include "monitor/stop_signals.h"
#include "protocol/monitor_decoder.h"

namespace scorpius::cli {
namespace {

struct DumpArgs {
  std::string file;
  std::string host;
  int port = 3200;
  std::uint64_t every = 1;
  std::uint64_t maxFrames = 0;
};

struct DumpCounts {
  std::uint64_t lines = 0;
  std::uint64_t bad = 0;
};

DumpCounts dumpStream(PayloadSource& source, const DumpArgs& args,
                      const std::function<bool()>& stop, std::ostream& out, std::string& fatal) {
  protocol::MonitorDecoder decoder;
  FrameSelection selection;
  selection.every = args.every;
  if (args.maxFrames > 0) selection.maxFrames = args.maxFrames;
  FrameSelector selector(selection);
  DumpCounts counts;
  Frame frame;
  while (!stop() && !selector.done()) {
    SourceItem item = source.next();
    if (item.kind == SourceItem::Kind::End) {
      fatal = item.message;
      break;
    }
    if (item.kind == SourceItem::Kind::Warning) {
      if (!item.message.empty()) std::cerr << "scorpius dump: warning: " << item.message << "\n";
      continue;
    }
    if (Status s = decoder.decode(item.payload); !s) {
      ++counts.bad;
      std::cerr << "scorpius dump: warning: " << source.where() << ": " << s.error().message
                << "\n";
      continue;
    }
    if (!decoder.hasScene()) continue;
    decoder.frameInto(frame);
    if (selector.consider(frame) == SelectReason::Skipped) continue;
    out << frameToJsonLine(frame) << '\n';
    ++counts.lines;
  }
  return counts;
}

int runDump(const DumpArgs& args) {
  if (args.file.empty() == args.host.empty()) {
    std::cerr << "scorpius dump: give either a FILE or --host\n";
    return 2;
  }
  StopSignals signals;
  auto stop = [&] { return signals.requested(); };
  std::unique_ptr<PayloadSource> source;
  if (!args.file.empty()) {
    auto opened = openFileSource(args.file);
    if (!opened) {
      std::cerr << "scorpius dump: " << opened.error().message << "\n";
      return 1;
    }
    source = std::move(opened).value();
  } else {
    LiveOptions live;
    live.endpoint = {args.host, args.port};
    source = std::make_unique<LiveServerSource>(live, stop);
  }
  std::string fatal;
  const DumpCounts counts = dumpStream(*source, args, stop, std::cout, fatal);
  std::cout.flush();
  std::cerr << "scorpius dump: " << counts.lines << " frames, " << counts.bad << " bad messages\n";
  if (!fatal.empty()) {
    std::cerr << "scorpius dump: " << fatal << "\n";
    return 1;
  }
  return counts.lines > 0 ? 0 : 1;
}

}  // namespace

void addDumpCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<DumpArgs>();
  CLI::App* cmd =
      app.add_subcommand("dump", "Write the parsed frames of a log or a live server as JSON lines");
  cmd->add_option("file", args->file, "sparkmonitor.log, .log.gz or a fixture capture");
  cmd->add_option("--host", args->host, "Live server host (instead of a file)");
  cmd->add_option("--port", args->port, "Live server monitor port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--every", args->every, "Write every Nth frame")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-frames", args->maxFrames, "Stop after this many frames");
  cmd->callback([args, &exit] { exit.value = runDump(*args); });
}

}  // namespace scorpius::cli
