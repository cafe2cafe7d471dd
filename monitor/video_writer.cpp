#include "monitor/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/png_writer.h"

extern char** environ;  // NOLINT: POSIX hands the environment to posix_spawn this way

namespace scorpius::cli {
namespace {

std::string errnoText() {
  return std::strerror(errno);
}

// posix_spawn with stdin/stdout/stderr redirected; -1 in a slot leaves that stream alone.
Result<int> spawn(const std::filesystem::path& program, const std::vector<std::string>& args,
                  int stdinFd, int stdoutFd, const std::filesystem::path& stderrFile) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdinFd >= 0) posix_spawn_file_actions_adddup2(&actions, stdinFd, 0);
  if (stdoutFd >= 0) posix_spawn_file_actions_adddup2(&actions, stdoutFd, 1);
  if (!stderrFile.empty()) {
    posix_spawn_file_actions_addopen(&actions, 2, stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
  }
  std::vector<char*> argv;
  std::vector<std::string> storage = args;
  storage.insert(storage.begin(), program.string());
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return Error{program.string() + ": cannot start: " + std::strerror(rc)};
  return static_cast<int>(pid);
}

int waitExit(int pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status)
                           : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// libx264 when this ffmpeg has it (Debian's does), else the always-built mpeg4 encoder.
std::string pickCodec(const std::filesystem::path& ffmpeg) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return "mpeg4";
  auto pid = spawn(ffmpeg, {"-hide_banner", "-encoders"}, -1, fds[1], "/dev/null");
  ::close(fds[1]);
  std::string listing;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    listing.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  if (pid) waitExit(*pid);
  return listing.find(" libx264 ") != std::string::npos ? "libx264" : "mpeg4";
}

std::vector<std::string> ffmpegArgs(const std::string& codec, int w, int h, double fps,
                                    const std::filesystem::path& out) {
  std::vector<std::string> a = {"-hide_banner", "-loglevel",
                                "error",        "-y",
                                "-f",           "rawvideo",
                                "-pix_fmt",     "rgba",
                                "-s",           std::to_string(w) + "x" + std::to_string(h),
                                "-framerate",   std::to_string(fps),
                                "-i",           "pipe:0",
                                "-vf",          "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                "-c:v",         codec,
                                "-pix_fmt",     "yuv420p"};
  if (codec == "libx264") {
    a.insert(a.end(), {"-preset", "veryfast", "-crf", "20"});
  } else {
    a.insert(a.end(), {"-q:v", "3"});
  }
  a.insert(a.end(), {"-f", "mp4", out.string()});
  return a;
}

}  // namespace

Result<std::filesystem::path> findProgram(std::string_view program) {
  const char* path = std::getenv("PATH");
  const std::string dirs = path != nullptr ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) {
      return candidate;
    }
    start = end + 1;
  }
  return Error{std::string(program) + ": not found on PATH (install the ffmpeg package for video)"};
}

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::filesystem::path& path, int width,
                                                       int height, double fps) {
  auto ffmpeg = findProgram("ffmpeg");
  if (!ffmpeg) return ffmpeg.error();
  if (width < 1 || height < 1) return Error{path.string() + ": no frame size"};
  const std::filesystem::path folder = path.parent_path().empty() ? "." : path.parent_path();
  if (std::error_code ec; !std::filesystem::is_directory(folder, ec)) {
    return Error{path.string() + ": no such folder " + folder.string()};
  }
  if (!(fps > 0.0 && fps <= 240.0))
    return Error{"--video-fps: " + std::to_string(fps) + " is out of range (0..240]"};
  std::unique_ptr<VideoWriter> v(new VideoWriter());
  v->path_ = path;
  const std::string stem =
      "." + path.filename().string() + ".partial-" + std::to_string(::getpid());
  v->temp_ = path.parent_path() / stem;
  v->ffmpegLog_ = path.parent_path() / (stem + ".log");
  v->width_ = width;
  v->height_ = height;
  v->codec_ = pickCodec(*ffmpeg);
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    return Error{"video: socketpair: " + errnoText()};
  }
  auto pid = spawn(*ffmpeg, ffmpegArgs(v->codec_, width, height, fps, v->temp_), fds[1], -1,
                   v->ffmpegLog_);
  ::close(fds[1]);
  if (!pid) {
    ::close(fds[0]);
    return pid.error();
  }
  v->socket_ = fds[0];
  v->pid_ = *pid;
  return v;
}

VideoWriter::~VideoWriter() {
  abort();
}

void VideoWriter::abort() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    waitExit(pid_);
  }
  pid_ = -1;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  std::filesystem::remove(ffmpegLog_, ec);
}

std::string VideoWriter::ffmpegProblem() const {
  std::ifstream in(ffmpegLog_);
  std::string line;
  std::getline(in, line);
  return line.empty() ? "no message" : line;
}

Status VideoWriter::add(const render::Image& frame) {
  if (socket_ < 0) return Error{path_.string() + ": the video is already closed"};
  if (frame.width != width_ || frame.height != height_) {
    return Error{path_.string() + ": frame " + std::to_string(frames_) + " is " +
                 std::to_string(frame.width) + "x" + std::to_string(frame.height) + ", not " +
                 std::to_string(width_) + "x" + std::to_string(height_)};
  }
  const std::uint8_t* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::send(socket_, p, left, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = ffmpegProblem();
      abort();
      return Error{"ffmpeg stopped reading frames for " + path_.string() + ": " + why};
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
  return Ok{};
}

Status VideoWriter::finish() {
  if (socket_ < 0) return Error{path_.string() + ": the video is already closed"};
  ::close(socket_);
  socket_ = -1;
  const int code = waitExit(pid_);
  pid_ = -1;
  if (code != 0) {
    const std::string why = ffmpegProblem();
    abort();
    return Error{"ffmpeg failed on " + path_.string() + " (exit " + std::to_string(code) +
                 "): " + why};
  }
  if (const int fd = ::open(temp_.c_str(), O_RDONLY); fd >= 0) {
    ::fsync(fd);  // the rename must not publish a file whose data is still in the page cache
    ::close(fd);
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    abort();
    return Error{path_.string() + ": " + ec.message()};
  }
  std::filesystem::remove(ffmpegLog_, ec);
  return Ok{};
}

namespace {

struct IndexedFrame {
  std::filesystem::path file;
  double time_s = 0.0;
};

Result<std::vector<IndexedFrame>> readIndex(const std::filesystem::path& dir) {
  const std::filesystem::path index = dir / "index.jsonl";
  std::ifstream in(index);
  if (!in) return Error{index.string() + ": cannot open (a frames folder of match or replay)"};
  std::vector<IndexedFrame> frames;
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("file") || !j["file"].is_string() || !j.contains("time") ||
        !j["time"].is_number()) {
      return Error{index.string() + ":" + std::to_string(lineNo) +
                   ": expected {\"file\": ..., \"time\": ...}"};
    }
    frames.push_back({dir / j["file"].get<std::string>(), j["time"].get<double>()});
  }
  if (frames.empty()) return Error{index.string() + ": lists no frame"};
  return frames;
}

// Real time: one video second per game second, from the median step between frames.
double realTimeFps(const std::vector<IndexedFrame>& frames) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const double dt = frames[i].time_s - frames[i - 1].time_s;
    if (dt > 1e-6) steps.push_back(dt);
  }
  if (steps.empty()) return 5.0;  // a still clock: the log recorder's 0.2 s step
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  return std::clamp(1.0 / steps[steps.size() / 2], 1.0, 60.0);
}

}  // namespace

Result<VideoSummary> writeVideoFromFrames(const std::filesystem::path& framesDir,
                                          const std::filesystem::path& mp4, double fps) {
  auto frames = readIndex(framesDir);
  if (!frames) return frames.error();
  VideoSummary summary;
  summary.fps = fps > 0.0 ? fps : realTimeFps(*frames);
  std::unique_ptr<VideoWriter> writer;
  for (const IndexedFrame& f : *frames) {
    auto image = render::decodePng(f.file);
    if (!image) return image.error();
    if (!writer) {
      auto opened = VideoWriter::open(mp4, image->width, image->height, summary.fps);
      if (!opened) return opened.error();
      writer = std::move(opened).value();
    }
    if (Status s = writer->add(*image); !s) return s.error();
    ++summary.frames;
  }
  if (Status s = writer->finish(); !s) return s.error();
  summary.codec = writer->codec();
  return summary;
}

void addVideoOptions(CLI::App& cmd, VideoCliArgs& args) {
  cmd.add_option("--video", args.file, "Also encode the frames into this MP4 (needs ffmpeg)");
  cmd.add_option("--video-fps", args.fps, "Video frame rate (default: real time)")
      ->check(CLI::Range(0.0, 240.0));
}

bool videoPossible(const VideoCliArgs& args, std::string_view command, std::ostream& err) {
  if (args.file.empty()) return true;
  auto ffmpeg = findProgram("ffmpeg");
  if (!ffmpeg) err << "scorpius " << command << ": --video: " << ffmpeg.error().message << "\n";
  return static_cast<bool>(ffmpeg);
}

int writeRunVideo(const VideoCliArgs& args, const std::string& framesDir, std::string_view command,
                  std::ostream& out, std::ostream& err) {
  if (args.file.empty()) return 0;
  auto video = writeVideoFromFrames(framesDir, args.file, args.fps);
  if (!video) {
    err << "scorpius " << command << ": --video: " << video.error().message << "\n";
    return 1;
  }
  out << "scorpius " << command << ": " << args.file << ": " << video->frames << " frames at "
      << video->fps << " fps (" << video->codec << ")\n";
  return 0;
}

}  // namespace scorpius::cli
