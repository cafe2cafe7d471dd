#pragma once
// Test helper: decodes a whole real capture once and keeps one snapshot per message.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol/capture_reader.h"
#include "protocol/monitor_decoder.h"
#include "protocol/sparkmonitor_log.h"

namespace scorpius::protocol::test {

inline std::string fixturePath(const std::string& name) {
  return std::string(SCORPIUS_FIXTURE_DIR) + "/" + name;
}

struct Snapshot {
  std::uint64_t index = 0;
  MonitorMessageKind kind = MonitorMessageKind::None;
  std::size_t topLevel = 0;
  std::size_t payloadBytes = 0;
  Frame frame;
};

struct Replay {
  std::vector<Snapshot> snapshots;
  std::vector<std::string> errors;
  MonitorCapture capture;  // empty for logs
};

// Decodes every message of a capture file (monitor sample or sphere kicks layout).
inline Replay replayCapture(const std::string& name) {
  Replay out;
  auto capture = readMonitorCapture(fixturePath(name));
  if (!capture) {
    out.errors.push_back(capture.error().message);
    return out;
  }
  out.capture = std::move(*capture);
  MonitorDecoder decoder;
  for (const CapturedMessage& m : out.capture.messages) {
    decoder.setNextMessageIndex(m.index);
    if (Status s = decoder.decode(m.payload); !s) {
      out.errors.push_back(s.error().message);
      continue;
    }
    out.snapshots.push_back(Snapshot{m.index, decoder.lastKind(), decoder.scene().topLevelCount(),
                                     m.payload.size(), decoder.frame()});
  }
  return out;
}

// Decodes every record of a sparkmonitor.log (plain or gzip); the index is the 0-based line.
inline Replay replayLog(const std::string& path) {
  Replay out;
  auto reader = SparkMonitorLogReader::open(path);
  if (!reader) {
    out.errors.push_back(reader.error().message);
    return out;
  }
  MonitorDecoder decoder;
  LogRecord record;
  for (;;) {
    auto more = reader->next(record);
    if (!more) {
      out.errors.push_back(more.error().message);
      continue;
    }
    if (!*more) break;
    decoder.setNextMessageIndex(record.line - 1);
    if (Status s = decoder.decode(record.payload); !s) {
      out.errors.push_back(s.error().message);
      continue;
    }
    out.snapshots.push_back(Snapshot{record.line - 1, decoder.lastKind(),
                                     decoder.scene().topLevelCount(), record.payload.size(),
                                     decoder.frame()});
  }
  return out;
}

inline const Player* findPlayer(const Frame& f, Side side, int unum) {
  for (const Player& p : f.players) {
    if (p.id.side == side && p.id.unum == unum) return &p;
  }
  return nullptr;
}

}  // namespace scorpius::protocol::test
