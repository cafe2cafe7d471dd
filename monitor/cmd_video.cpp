// `scorpius video FRAMES_DIR OUT.mp4`: the frames a match or replay wrote (in index.jsonl
// order) as one MP4, through ffmpeg. `--video` on match and replay does the same after the run.

#include <iostream>
#include <memory>

#include "monitor/commands.h"
#include "monitor/video_writer.h"

namespace scorpius::cli {
namespace {

struct VideoArgs {
  std::string framesDir;
  VideoCliArgs video;
};

}  // namespace

void addVideoCommand(CLI::App& app, ExitCode& exit) {
  auto args = std::make_shared<VideoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "video", "Encode a frames folder (match or replay --out) into an MP4 with ffmpeg");
  cmd->add_option("frames", args->framesDir, "Folder with index.jsonl and its PNG frames")
      ->required();
  cmd->add_option("out", args->video.file, "MP4 file to write")->required();
  cmd->add_option("--fps", args->video.fps, "Frame rate (default: real time from the index)")
      ->check(CLI::Range(0.0, 240.0));
  cmd->callback([args, &exit] {
    exit.value = videoPossible(args->video, "video", std::cerr)
                     ? writeRunVideo(args->video, args->framesDir, "video", std::cout, std::cerr)
                     : 1;
  });
}

}  // namespace scorpius::cli
