#include "monitor/file_source.h"

#include <fstream>

#include "protocol/capture_reader.h"
#include "protocol/sparkmonitor_log.h"

namespace scorpius::cli {
namespace {

class LogFileSource final : public PayloadSource {
 public:
  explicit LogFileSource(protocol::SparkMonitorLogReader reader) : reader_(std::move(reader)) {}

  SourceItem next() override {
    const Result<bool> got = reader_.next(record_);
    if (!got) return {SourceItem::Kind::Warning, {}, got.error().message, true};
    if (!*got) return {SourceItem::Kind::End, {}, {}, false};
    return {SourceItem::Kind::Payload, record_.payload, {}, false};
  }

  [[nodiscard]] std::string where() const override {
    return reader_.path() + ":" + std::to_string(record_.line);
  }

 private:
  protocol::SparkMonitorLogReader reader_;
  protocol::LogRecord record_;
};

class CaptureFileSource final : public PayloadSource {
 public:
  CaptureFileSource(protocol::MonitorCapture capture, std::string name)
      : capture_(std::move(capture)), name_(std::move(name)) {}

  SourceItem next() override {
    if (next_ >= capture_.messages.size()) return {SourceItem::Kind::End, {}, {}, false};
    current_ = next_++;
    return {SourceItem::Kind::Payload, capture_.messages[current_].payload, {}, false};
  }

  [[nodiscard]] std::string where() const override {
    if (capture_.messages.empty()) return name_;
    return name_ + ":" + std::to_string(capture_.messages[current_].line);
  }

 private:
  protocol::MonitorCapture capture_;
  std::string name_;
  std::size_t next_ = 0;
  std::size_t current_ = 0;
};

// A log line starts with "((" or is gzip; a fixture capture starts with '#' or a digit.
Result<bool> looksLikeLog(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open file"};
  char head[2] = {0, 0};
  in.read(head, 2);
  if (in.gcount() == 0) return Error{path.string() + ": file is empty"};
  const bool gzip =
      static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b;
  return gzip || head[0] == '(';
}

}  // namespace

Result<std::unique_ptr<PayloadSource>> openFileSource(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Error{path.string() + ": no such file"};
  }
  const Result<bool> isLog = looksLikeLog(path);
  if (!isLog) return isLog.error();
  if (*isLog) {
    auto reader = protocol::SparkMonitorLogReader::open(path);
    if (!reader) return reader.error();
    return std::unique_ptr<PayloadSource>(
        std::make_unique<LogFileSource>(std::move(reader).value()));
  }
  auto capture = protocol::readMonitorCapture(path);
  if (!capture) return capture.error();
  return std::unique_ptr<PayloadSource>(
      std::make_unique<CaptureFileSource>(std::move(capture).value(), path.string()));
}

}  // namespace scorpius::cli
