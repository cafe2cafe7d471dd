#pragma once
// The scorpius binary in a child process, as a user's shell would run it, with the two things a
// fault test needs: a file-size limit (RLIMIT_FSIZE: writes past it fail with EFBIG, like a full
// disk, and need no root or mount) and signals sent while it runs.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scorpius::test {

struct ChildOptions {
  std::optional<long> maxFileBytes;  // RLIMIT_FSIZE of the child; SIGXFSZ is ignored
  std::filesystem::path output;      // stdout and stderr together
};

class Child {
 public:
  // Starts `program args...`; valid() is false when fork or exec failed.
  Child(const std::string& program, const std::vector<std::string>& args,
        const ChildOptions& options);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  [[nodiscard]] bool valid() const { return pid_ > 0; }
  void signal(int signo) const;
  // True once the child has exited (with exitCode() set); waits at most timeout_s.
  bool wait(double timeout_s);
  [[nodiscard]] int exitCode() const { return exitCode_; }  // -1: killed by a signal
  [[nodiscard]] bool running();

 private:
  pid_t pid_ = -1;
  int exitCode_ = -1;
  bool exited_ = false;
};

std::string readFile(const std::filesystem::path& path);

}  // namespace scorpius::test
