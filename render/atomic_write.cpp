// writeFileAtomically (declared in png_writer.h): temp file in the same folder + fsync + rename.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "render/png_writer.h"

namespace scorpius::render {
namespace {

Error failure(const std::filesystem::path& path, const char* what, int error) {
  return Error{path.string() + ": " + what + ": " + std::strerror(error)};
}

bool writeAll(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;  // a zero-length write on a regular file means no room
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes, bool fsyncFile) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  // Hidden and suffixed, so globs for frame_*.png never match a file still being written.
  std::string temp = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return failure(path, "cannot create temporary file", errno);
  auto abandon = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    return failure(path, what, error);
  };
  if (!writeAll(fd, bytes)) return abandon("write failed");
  if (fsyncFile && ::fsync(fd) != 0) return abandon("fsync failed");
  // mkstemp makes 0600 files; frames are ordinary outputs, readable like any other file.
  if (::fchmod(fd, 0644) != 0) return abandon("chmod failed");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    return failure(path, "close failed", error);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    return failure(path, "rename failed", error);
  }
  return Ok{};
}

}  // namespace scorpius::render
