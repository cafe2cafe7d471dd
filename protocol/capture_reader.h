#pragma once
// Readers for the text captures in shared/fixtures (their README section 1.1 and 5):
//   monitor sample:  "<idx>\t<seconds>\t<length>\t<payload>" and "# SENT before msg N: <cmd>"
//   sphere kicks:    "<idx>\t<seconds>\t<payload>" and "# CMD\t<seconds>\t<cmd>"
// Other lines starting with '#' are comments. Both layouts are told apart per line by the
// number of tab-separated columns before the payload (which always starts with '(').

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "soccer/result.h"

namespace scorpius::protocol {

struct CapturedMessage {
  std::uint64_t index = 0;                      // the capture's own message index
  double clock_s = 0.0;                         // client seconds since connect
  std::optional<std::uint64_t> declaredLength;  // length column (monitor sample only)
  std::string payload;                          // without length prefix
  std::size_t line = 0;                         // 1-based line in the file
};

// A trainer command the capturing monitor sent.
struct CapturedCommand {
  std::optional<std::uint64_t> beforeMessage;  // "# SENT before msg N"
  std::optional<double> clock_s;               // "# CMD <t>"
  std::string command;
  std::size_t line = 0;
};

struct MonitorCapture {
  std::vector<CapturedMessage> messages;
  std::vector<CapturedCommand> commands;
};

// `name` labels errors: "<name>:<line>: <what>". A declared length that differs from the
// payload's is an error (the captured message is truncated or corrupt).
Result<MonitorCapture> parseMonitorCapture(std::string_view text, std::string_view name);
Result<MonitorCapture> readMonitorCapture(const std::filesystem::path& path);

// Whole-file read with a clear error; shared by the capture readers.
Result<std::string> readTextFile(const std::filesystem::path& path);

}  // namespace scorpius::protocol
