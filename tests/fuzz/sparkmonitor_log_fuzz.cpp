// sparkmonitor.log reader, plain and gzip. The first input byte chooses the form: even, the rest
// is the file as it is (which may itself start with the gzip magic); odd, the rest is gzip-
// compressed first, so the reader's line logic also meets valid compressed streams. Reading
// always ends, in bounded memory, with every record of at most the line limit.

#include <sys/mman.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "protocol/sparkmonitor_log.h"

namespace {

using scorpius::fuzz::check;

constexpr std::size_t kMaxLine = 512;  // small, so over-long lines are common

// A 4 KiB window (inputs are at most -max_len=4096 bytes) and a small hash table: the default
// 32 KiB window and memLevel 8 made deflateInit2 allocate and zero 256 KiB per input, which
// took longer than the reading under test. The stream is still ordinary gzip.
std::vector<std::uint8_t> gzipped(const std::uint8_t* data, std::size_t size) {
  z_stream z{};
  check(deflateInit2(&z, 6, Z_DEFLATED, 12 + 16, 2, Z_DEFAULT_STRATEGY) == Z_OK, "deflateInit2");
  std::vector<std::uint8_t> out(deflateBound(&z, size) + 32);
  z.next_in = const_cast<std::uint8_t*>(data);
  z.avail_in = static_cast<uInt>(size);
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  check(deflate(&z, Z_FINISH) == Z_STREAM_END, "deflate");
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// The bytes as a file the reader can open by name, without touching the disk.
class MemoryFile {
 public:
  MemoryFile() : fd_(memfd_create("fuzz-log", MFD_CLOEXEC)) { check(fd_ >= 0, "memfd_create"); }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  std::string path(const std::uint8_t* data, std::size_t size) const {
    check(::ftruncate(fd_, 0) == 0, "ftruncate");
    check(::pwrite(fd_, data, size, 0) == static_cast<ssize_t>(size), "pwrite");
    return "/proc/self/fd/" + std::to_string(fd_);
  }

 private:
  int fd_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const MemoryFile file;  // one descriptor for the whole run
  std::vector<std::uint8_t> body(data + 1, data + size);
  if ((data[0] & 1) != 0) body = gzipped(body.data(), body.size());
  auto reader = scorpius::protocol::SparkMonitorLogReader::open(file.path(body.data(), body.size()),
                                                                kMaxLine);
  if (!reader) return 0;
  scorpius::protocol::LogRecord record;
  // Every call consumes at least one byte of the file or reaches the end; deflate expands at
  // most 1032:1, so the decompressed bytes bound the calls.
  const std::size_t maxCalls = (size + 1) * 1100;
  for (std::size_t calls = 0;; ++calls) {
    check(calls <= maxCalls, "the log reader does not advance");
    auto got = reader->next(record);
    if (!got) {
      scorpius::fuzz::checkOneLine(got.error().message);
      continue;
    }
    if (!*got) break;
    check(record.payload.size() + record.drawings.size() <= kMaxLine, "a record over the limit");
    check(record.payload.find('\n') == std::string_view::npos, "a record holds a newline");
  }
  return 0;
}
