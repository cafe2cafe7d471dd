#include "child_process.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <iterator>
#include <thread>

namespace scorpius::test {

Child::Child(const std::string& program, const std::vector<std::string>& args,
             const ChildOptions& options) {
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (std::string& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  const std::string output = options.output.string();
  pid_ = ::fork();
  if (pid_ != 0) return;
  // In the child: only async-signal-safe calls until exec.
  const int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
  }
  // The test runner may block signals; the child starts with none blocked, as from a shell.
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  if (options.maxFileBytes) {
    ::signal(SIGXFSZ, SIG_IGN);  // survives exec: writes fail with EFBIG instead of killing
    const rlimit limit{static_cast<rlim_t>(*options.maxFileBytes),
                       static_cast<rlim_t>(*options.maxFileBytes)};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ::execv(raw[0], raw.data());
  ::_exit(127);
}

Child::~Child() {
  if (valid() && !exited_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void Child::signal(int signo) const {
  if (valid() && !exited_) ::kill(pid_, signo);  // never a reaped pid the system reused
}

bool Child::running() {
  if (!valid() || exited_) return false;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    exited_ = true;
    exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return false;
  }
  return true;
}

bool Child::wait(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return exited_;
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace scorpius::test
