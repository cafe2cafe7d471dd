#pragma once
// FrameSink: numbered PNG frames plus index.jsonl, encoded on worker threads while the caller
// renders the next frame. Every PNG is written atomically (never a partial file); index lines
// are appended in submission order as frames complete. After the first error every later
// submit() fails with that error, so a run stops cleanly instead of leaving gaps.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"
#include "render/image_finisher.h"
#include "render/png_writer.h"
#include "soccer/result.h"

namespace scorpius::render {

// What index.jsonl records for one frame.
struct FrameInfo {
  std::uint64_t cycle = 0;  // names the file: frame_<cycle, 6 digits>.png
  double time_s = 0.0;
  int half = 1;
  std::string playMode;  // playModeName()
  int scoreLeft = 0;
  int scoreRight = 0;
};

struct FrameSinkOptions {
  std::filesystem::path dir;
  PngOptions png;
  int encoderThreads = 1;  // one measured best next to LP_NUM_THREADS=0 (rendering-stack.md 2.4)
  int queueCapacity = 3;   // images waiting for an encoder; submit() blocks beyond this
  bool fsyncEachFile = true;
};

class FrameSink {
 public:
  // Creates the folder if needed and checks that a file can be created in it.
  static Result<std::unique_ptr<FrameSink>> create(const FrameSinkOptions& options);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Queues one frame; blocks while the queue is full. Fails once any earlier frame failed.
  // `finisher`, when set, completes the image on a worker before it is encoded. Finishers
  // run one at a time and in submission order, whatever the number of encoder threads
  // (the renderer's need it: Renderer::renderDeferred).
  Status submit(Image image, FrameInfo info, std::unique_ptr<ImageFinisher> finisher = nullptr);
  // An image whose storage an encoder has finished with (or an empty one): rendering into it
  // instead of a fresh Image saves a 3.7 MB allocation and its page faults per 720p frame.
  Image takeSpareImage();
  // Waits until every frame submitted so far is written (or failed) and returns the first
  // error if any; the sink stays open. A long stream measures its steady state this way.
  Status drain();
  // Waits for every queued frame, stops the workers, and returns the first error if any.
  Status finish();

  [[nodiscard]] static std::string fileNameFor(std::uint64_t cycle);
  [[nodiscard]] const std::filesystem::path& dir() const { return options_.dir; }

 private:
  struct Job {
    std::uint64_t sequence;
    Image image;
    FrameInfo info;
    std::unique_ptr<ImageFinisher> finisher;
  };
  FrameSink(FrameSinkOptions options, std::ofstream index);
  void workerLoop();
  // Runs the job's finisher (if any) once every earlier job has passed here.
  void finishInTurn(Job& job);
  Status writeFrame(const Job& job, PngEncoder& encoder) const;
  void complete(Job job, const Status& status);
  void appendIndexLine(const FrameInfo& info);

  FrameSinkOptions options_;
  std::ofstream index_;
  std::mutex mutex_;
  std::condition_variable queueChanged_;
  std::deque<Job> queue_;
  std::map<std::uint64_t, std::optional<FrameInfo>>
      done_;  // finished out of order; nullopt = failed
  std::uint64_t nextSequence_ = 0;
  std::uint64_t nextFinished_ = 0;  // the next job to pass finishInTurn
  std::uint64_t nextIndexed_ = 0;
  std::uint64_t indexBytes_ = 0;  // bytes of whole lines in index.jsonl
  std::vector<Image> spares_;     // encoded images kept for reuse, at most queueCapacity
  std::optional<Error> firstError_;
  bool indexClosed_ = false;
  bool stopping_ = false;
  bool finished_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace scorpius::render
