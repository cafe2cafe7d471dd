#pragma once
// The decision-trace wire and file format: a compact, versioned little-endian binary encoding
// of soccer::DecisionTrace, used for one UDP datagram per agent per cycle and, length-prefixed,
// for the trace file written next to a match log.
//
// Record: "ST" magic, u8 version (kTraceFormatVersion), u8 flags (bit 0: trimmed to fit), then
// the trace's fields in declaration order (doubles as IEEE-754 binary64, so a round trip is
// exact; strings and vectors carry a u16 count).
// File: the 8 bytes "SCTRACE1", then records, each preceded by its u32 byte length.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string_view>
#include <vector>

#include "soccer/decision_trace.h"
#include "soccer/result.h"

namespace scorpius::protocol {

inline constexpr std::uint8_t kTraceFormatVersion = 1;
inline constexpr std::size_t kTraceDatagramLimit = 8192;  // well under UDP's 65507
inline constexpr std::string_view kTraceFileMagic = "SCTRACE1";

struct EncodedTrace {
  std::vector<std::uint8_t> bytes;
  bool trimmed = false;  // fired rules, checks and per-opponent pass details were dropped
};

// Full encoding: fails only when a string or list is longer than 65535.
Result<std::vector<std::uint8_t>> encodeTrace(const DecisionTrace& trace);
// For one datagram: the full encoding when it fits `limit`, else a trimmed one (marked in the
// flags); an error when even that does not fit.
Result<EncodedTrace> encodeTraceDatagram(const DecisionTrace& trace,
                                         std::size_t limit = kTraceDatagramLimit);
// Errors: "<input>:<offset>: <what>", one line.
Result<DecisionTrace> decodeTrace(std::span<const std::uint8_t> bytes,
                                  std::string_view inputName = "trace");

// Appends records to a trace file; the header is written on open.
class TraceFileWriter {
 public:
  static Result<TraceFileWriter> open(const std::filesystem::path& path);
  Status write(const DecisionTrace& trace);
  Status flush();

 private:
  explicit TraceFileWriter(std::filesystem::path path);
  std::filesystem::path path_;
  std::ofstream out_;
};

Result<std::vector<DecisionTrace>> readTraceFile(const std::filesystem::path& path);
// The same from bytes in memory; `inputName` names them in errors.
Result<std::vector<DecisionTrace>> decodeTraceFile(std::span<const std::uint8_t> bytes,
                                                   std::string_view inputName);

}  // namespace scorpius::protocol
