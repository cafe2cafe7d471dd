#include "protocol/capture_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "protocol/sexpr_number.h"

namespace scorpius::protocol {
namespace {

Error lineError(std::string_view name, std::size_t line, std::string_view what) {
  return Error{std::string(name) + ":" + std::to_string(line) + ": " + std::string(what)};
}

// Splits off the text up to the next tab.
std::string_view takeColumn(std::string_view& rest) {
  const std::size_t tab = rest.find('\t');
  std::string_view col = rest.substr(0, tab);
  rest = tab == std::string_view::npos ? std::string_view{} : rest.substr(tab + 1);
  return col;
}

// "# SENT before msg N: cmd" or "# CMD\tt\tcmd"; other comments yield nothing.
std::optional<CapturedCommand> parseCommentCommand(std::string_view line) {
  constexpr std::string_view kSent = "# SENT before msg ";
  constexpr std::string_view kCmd = "# CMD\t";
  CapturedCommand c;
  if (line.starts_with(kSent)) {
    std::string_view rest = line.substr(kSent.size());
    const std::size_t colon = rest.find(':');
    if (colon == std::string_view::npos) return std::nullopt;
    const auto n = parseInt(rest.substr(0, colon));
    if (!n || *n < 0) return std::nullopt;
    c.beforeMessage = static_cast<std::uint64_t>(*n);
    rest.remove_prefix(colon + 1);
    while (rest.starts_with(' ')) rest.remove_prefix(1);
    c.command.assign(rest);
    return c;
  }
  if (line.starts_with(kCmd)) {
    std::string_view rest = line.substr(kCmd.size());
    const auto t = parseDouble(takeColumn(rest));
    if (!t) return std::nullopt;
    c.clock_s = *t;
    c.command.assign(rest);
    return c;
  }
  return std::nullopt;
}

Result<CapturedMessage> parseDataLine(std::string_view line, std::string_view name,
                                      std::size_t lineNo) {
  CapturedMessage m;
  m.line = lineNo;
  std::string_view rest = line;
  const auto index = parseInt(takeColumn(rest));
  const auto clock = parseDouble(takeColumn(rest));
  if (!index || *index < 0 || !clock) {
    return lineError(name, lineNo, "expected '<index>\\t<seconds>\\t...' in a data line");
  }
  m.index = static_cast<std::uint64_t>(*index);
  m.clock_s = *clock;
  if (!rest.starts_with('(')) {
    const auto length = parseInt(takeColumn(rest));
    if (!length || *length < 0) return lineError(name, lineNo, "expected a payload length column");
    m.declaredLength = static_cast<std::uint64_t>(*length);
    if (*m.declaredLength != rest.size()) {
      return lineError(name, lineNo,
                       "length field " + std::to_string(*m.declaredLength) + " differs from the " +
                           std::to_string(rest.size()) + "-byte payload (truncated message)");
    }
  }
  m.payload.assign(rest);
  return m;
}

}  // namespace

Result<MonitorCapture> parseMonitorCapture(std::string_view text, std::string_view name) {
  MonitorCapture capture;
  std::size_t lineNo = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++lineNo;
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (line.empty()) continue;
    if (line.starts_with('#')) {
      if (auto c = parseCommentCommand(line)) {
        c->line = lineNo;
        capture.commands.push_back(std::move(*c));
      }
      continue;
    }
    auto m = parseDataLine(line, name, lineNo);
    if (!m) return m.error();
    capture.messages.push_back(std::move(*m));
  }
  return capture;
}

Result<std::string> readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open: " + std::strerror(errno)};
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Error{path.string() + ": read error"};
  return std::move(ss).str();
}

Result<MonitorCapture> readMonitorCapture(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseMonitorCapture(*text, path.string());
}

}  // namespace scorpius::protocol
