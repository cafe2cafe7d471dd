#pragma once
// sparkmonitor.log: one monitor payload per line, no length prefix, '\n'-terminated
// (simspark-protocols.md section 3.9), plain or gzip-compressed (told apart by the gzip magic
// bytes, not the file name). The reader streams in constant memory: one read chunk plus the
// longest line. RoboViz-recorded logs put drawing datagrams "[b0, b1, ...]" in front of some
// lines (roboviz-drawing-protocol.md section 8); they are split off into `drawings`.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "soccer/result.h"

namespace scorpius::protocol {

inline constexpr std::size_t kDefaultMaxLogLineBytes = std::size_t{64} << 20;  // as for frames

struct LogRecord {
  std::string_view payload;   // the monitor message; valid until the next call to next()
  std::string_view drawings;  // leading "[...]" groups of a RoboViz log, else empty
  std::uint64_t line = 0;     // 1-based line number
};

class SparkMonitorLogReader {
 public:
  static Result<SparkMonitorLogReader> open(const std::filesystem::path& path,
                                            std::size_t maxLineBytes = kDefaultMaxLogLineBytes);

  // true with `record` filled, false at a clean end of the file, or an Error naming
  // "<path>:<line>" for a line cut short at the end of the file, an over-long line or a read
  // error. After an error about one line, next() goes on with the following line; the caller
  // resynchronises at the next full scene.
  Result<bool> next(LogRecord& record);

  [[nodiscard]] bool compressed() const { return compressed_; }
  [[nodiscard]] std::uint64_t linesRead() const { return line_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  // Bytes of the line buffer: one read chunk (the file's size rounded up to a power of two, 4 KiB
  // at least, 256 KiB at most) plus whatever the longest line so far needed.
  [[nodiscard]] std::size_t bufferBytes() const { return buffer_.size(); }

 private:
  struct GzCloser {
    void operator()(void* file) const;
  };
  SparkMonitorLogReader() = default;
  Result<bool> fill();  // reads one more chunk; false at end of file
  Error lineError(std::uint64_t line, std::string_view what) const;

  std::unique_ptr<void, GzCloser> file_;
  std::string path_;
  std::string buffer_;
  std::size_t begin_ = 0;    // start of the unconsumed bytes in buffer_
  std::size_t end_ = 0;      // end of the valid bytes in buffer_
  std::size_t scanned_ = 0;  // bytes after begin_ known to hold no '\n'
  std::size_t maxLine_ = kDefaultMaxLogLineBytes;
  std::size_t chunk_ = 0;  // bytes per read, chosen by open() from the file's size
  std::uint64_t line_ = 0;
  bool eof_ = false;
  bool skipping_ = false;  // discarding the rest of an over-long line
  bool compressed_ = false;
};

// Writes our embedded server's logs in the same format; gzip when asked. close() flushes and
// reports errors; the destructor closes silently.
class SparkMonitorLogWriter {
 public:
  static Result<SparkMonitorLogWriter> create(const std::filesystem::path& path, bool gzip);

  // Appends one payload and '\n'. A payload containing '\n' would break the format: refused.
  Status write(std::string_view payload);
  Status close();
  [[nodiscard]] std::uint64_t linesWritten() const { return lines_; }

 private:
  struct GzCloser {
    void operator()(void* file) const;
  };
  SparkMonitorLogWriter() = default;
  std::unique_ptr<void, GzCloser> file_;
  std::string path_;
  std::uint64_t lines_ = 0;
};

}  // namespace scorpius::protocol
