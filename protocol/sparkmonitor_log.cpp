#include "protocol/sparkmonitor_log.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>

namespace scorpius::protocol {
namespace {

constexpr std::size_t kChunkBytes = 256 * 1024;
constexpr std::size_t kMinChunkBytes = 4 * 1024;

// A small file gets a read chunk that just holds it: allocating and zeroing 256 KiB (and zlib's
// 768 KiB of buffers) to read a few hundred bytes cost more than the reading. Files whose size
// is unknown (pipes, devices) get the full chunk. For gzip the chunk bounds the compressed bytes
// per read; longer decompressed lines grow the line buffer as in any file.
std::size_t chunkBytesFor(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size >= kChunkBytes) return kChunkBytes;
  return std::max(kMinChunkBytes, std::bit_ceil(static_cast<std::size_t>(size) + 1));
}

// Splits the leading "[...]" drawing groups of a RoboViz log line off the payload.
void splitDrawings(std::string_view line, LogRecord& record) {
  std::size_t pos = 0;
  while (pos < line.size() && line[pos] == '[') {
    const std::size_t close = line.find(']', pos);
    if (close == std::string_view::npos) break;
    pos = close + 1;
  }
  record.drawings = line.substr(0, pos);
  record.payload = line.substr(pos);
}

}  // namespace

void SparkMonitorLogReader::GzCloser::operator()(void* file) const {
  gzclose_r(static_cast<gzFile>(file));
}

void SparkMonitorLogWriter::GzCloser::operator()(void* file) const {
  gzclose_w(static_cast<gzFile>(file));
}

Result<SparkMonitorLogReader> SparkMonitorLogReader::open(const std::filesystem::path& path,
                                                          std::size_t maxLineBytes) {
  SparkMonitorLogReader r;
  r.path_ = path.string();
  r.maxLine_ = maxLineBytes;
  errno = 0;
  // gzopen reads plain files transparently; the magic bytes only tell us which one it is.
  gzFile f = gzopen(r.path_.c_str(), "rb");
  if (f == nullptr) {
    return Error{r.path_ + ": cannot open for reading: " +
                 (errno != 0 ? std::strerror(errno) : "out of memory")};
  }
  r.file_.reset(f);
  r.chunk_ = chunkBytesFor(path);
  gzbuffer(f, static_cast<unsigned>(r.chunk_));
  // gzdirect looks at the first bytes through the stream already open (no second open of the
  // file): 0 when they are the gzip magic, so the stream is inflated.
  r.compressed_ = gzdirect(f) == 0;
  r.buffer_.resize(r.chunk_);
  return r;
}

Error SparkMonitorLogReader::lineError(std::uint64_t line, std::string_view what) const {
  return Error{path_ + ":" + std::to_string(line) + ": " + std::string(what)};
}

Result<bool> SparkMonitorLogReader::fill() {
  if (begin_ > 0) {  // keep the unfinished line at the front
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (buffer_.size() - end_ < chunk_ / 2) buffer_.resize(buffer_.size() * 2);
  const auto space = static_cast<unsigned>(buffer_.size() - end_);
  const int n = gzread(static_cast<gzFile>(file_.get()), buffer_.data() + end_, space);
  if (n < 0) {
    int code = 0;
    const char* msg = gzerror(static_cast<gzFile>(file_.get()), &code);
    eof_ = true;  // a damaged stream gives no more data; never retry forever
    return lineError(line_ + 1, std::string("read error: ") + msg);
  }
  if (n == 0) {
    eof_ = true;
    return false;
  }
  end_ += static_cast<std::size_t>(n);
  return true;
}

Result<bool> SparkMonitorLogReader::next(LogRecord& record) {
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const void* nl = std::memchr(start + scanned_, '\n', end_ - begin_ - scanned_);
    if (nl != nullptr) {
      const auto len = static_cast<std::size_t>(static_cast<const char*>(nl) - start);
      std::string_view line(start, len);
      begin_ += len + 1;
      scanned_ = 0;
      ++line_;
      if (skipping_ || len > maxLine_) {
        skipping_ = false;
        return lineError(line_, "line longer than " + std::to_string(maxLine_) + " bytes");
      }
      if (line.ends_with('\r')) line.remove_suffix(1);
      if (line.empty()) continue;  // a blank line carries no message
      splitDrawings(line, record);
      record.line = line_;
      return true;
    }
    scanned_ = end_ - begin_;
    if (scanned_ > maxLine_) {  // drop what we have and look for the line's end
      skipping_ = true;
      begin_ = end_;
      scanned_ = 0;
    }
    if (eof_) {
      if (begin_ == end_ && !skipping_) return false;
      const std::size_t cut = end_ - begin_;
      begin_ = end_;
      scanned_ = 0;
      skipping_ = false;
      ++line_;
      return lineError(line_, "record cut short at the end of the file (" + std::to_string(cut) +
                                  " bytes without a newline)");
    }
    auto more = fill();
    if (!more) return more.error();
  }
}

Result<SparkMonitorLogWriter> SparkMonitorLogWriter::create(const std::filesystem::path& path,
                                                            bool gzip) {
  SparkMonitorLogWriter w;
  w.path_ = path.string();
  errno = 0;
  // "T" writes without compression through the same gz API.
  gzFile f = gzopen(w.path_.c_str(), gzip ? "wb6" : "wbT");
  if (f == nullptr) {
    return Error{w.path_ + ": cannot open for writing: " +
                 (errno != 0 ? std::strerror(errno) : "out of memory")};
  }
  w.file_.reset(f);
  return w;
}

Status SparkMonitorLogWriter::write(std::string_view payload) {
  if (!file_) return Error{path_ + ": write after close"};
  if (payload.find('\n') != std::string_view::npos) {
    return Error{path_ + ":" + std::to_string(lines_ + 1) + ": payload contains a newline"};
  }
  auto* f = static_cast<gzFile>(file_.get());
  if (!payload.empty() && gzwrite(f, payload.data(), static_cast<unsigned>(payload.size())) == 0) {
    int code = 0;
    return Error{path_ + ":" + std::to_string(lines_ + 1) + ": write error: " + gzerror(f, &code)};
  }
  if (gzputc(f, '\n') < 0) {
    int code = 0;
    return Error{path_ + ":" + std::to_string(lines_ + 1) + ": write error: " + gzerror(f, &code)};
  }
  ++lines_;
  return Ok{};
}

Status SparkMonitorLogWriter::close() {
  if (!file_) return Ok{};
  const int rc = gzclose_w(static_cast<gzFile>(file_.release()));
  if (rc != Z_OK)
    return Error{path_ + ": error closing the log (zlib code " + std::to_string(rc) + ")"};
  return Ok{};
}

}  // namespace scorpius::protocol
