#pragma once
// MP4 video through ffmpeg (when it is installed): raw RGBA frames are piped to an ffmpeg child
// process that encodes H.264 (libx264) or, when that encoder is missing, MPEG-4 part 2. The
// file is written under a temporary name beside the target and renamed only when ffmpeg
// succeeded, so an MP4 on disk is always whole.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "render/image.h"
#include "soccer/result.h"

namespace scorpius::cli {

// The full path of `program` in $PATH, or "ffmpeg: not found on PATH (...)".
Result<std::filesystem::path> findProgram(std::string_view program);

class VideoWriter {
 public:
  // Starts ffmpeg; `fps` frames per second of video. Odd sizes are padded by one pixel
  // (H.264's 4:2:0 needs even sides).
  static Result<std::unique_ptr<VideoWriter>> open(const std::filesystem::path& path, int width,
                                                   int height, double fps);
  // Without finish(): stops ffmpeg and removes the temporary file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  Status add(const render::Image& frame);
  // Ends the stream, waits for ffmpeg and renames the file into place.
  Status finish();
  [[nodiscard]] const std::string& codec() const { return codec_; }

 private:
  VideoWriter() = default;
  void abort();
  [[nodiscard]] std::string ffmpegProblem() const;

  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::filesystem::path ffmpegLog_;
  std::string codec_;
  int width_ = 0;
  int height_ = 0;
  int socket_ = -1;  // our end of the frames stream (a socket: a dead ffmpeg is an error, not
                     // a SIGPIPE)
  int pid_ = -1;
  std::uint64_t frames_ = 0;
};

struct VideoSummary {
  std::uint64_t frames = 0;
  double fps = 0.0;
  std::string codec;
};

// Encodes the frames a render wrote (DIR/index.jsonl, in its order) into `mp4`. fps 0: real
// time, from the median game-time step between the indexed frames.
Result<VideoSummary> writeVideoFromFrames(const std::filesystem::path& framesDir,
                                          const std::filesystem::path& mp4, double fps);

// --video FILE.mp4 and --video-fps on a rendering command (replay, match).
struct VideoCliArgs {
  std::string file;
  double fps = 0.0;
};
void addVideoOptions(CLI::App& cmd, VideoCliArgs& args);
// Before rendering: with --video, that ffmpeg is there (one line and false when not).
bool videoPossible(const VideoCliArgs& args, std::string_view command, std::ostream& err);
// After a successful render into `framesDir`: the video, and the exit code (0 ok, 1 failed).
int writeRunVideo(const VideoCliArgs& args, const std::string& framesDir, std::string_view command,
                  std::ostream& out, std::ostream& err);

}  // namespace scorpius::cli
