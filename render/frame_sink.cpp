#include "render/frame_sink.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace scorpius::render {
namespace {

Status checkWritable(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create output folder: " + ec.message()};
  if (!std::filesystem::is_directory(dir, ec)) {
    return Error{dir.string() + ": output path is not a folder"};
  }
  const std::vector<std::uint8_t> probe = {'o', 'k'};
  const std::filesystem::path probePath = dir / ".scorpius-write-probe";
  if (auto written = writeFileAtomically(probePath, probe, false); !written) {
    return Error{dir.string() + ": output folder is not writable (" + written.error().message +
                 ")"};
  }
  std::filesystem::remove(probePath, ec);
  return Ok{};
}

// JSON string escaping for the few characters a play mode or file name could hold.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string indexLine(const std::string& file, const FrameInfo& info) {
  char time[32];
  // Shortest text that reads back to the same double: exact and readable ("0.04").
  const auto end = std::to_chars(time, time + sizeof time, info.time_s).ptr;
  return "{\"file\":" + quoted(file) + ",\"cycle\":" + std::to_string(info.cycle) +
         ",\"time\":" + std::string(time, end) + ",\"half\":" + std::to_string(info.half) +
         ",\"play_mode\":" + quoted(info.playMode) +
         ",\"score_left\":" + std::to_string(info.scoreLeft) +
         ",\"score_right\":" + std::to_string(info.scoreRight) + "}";
}

}  // namespace

std::string FrameSink::fileNameFor(std::uint64_t cycle) {
  char name[40];
  std::snprintf(name, sizeof name, "frame_%06llu.png", static_cast<unsigned long long>(cycle));
  return name;
}

Result<std::unique_ptr<FrameSink>> FrameSink::create(const FrameSinkOptions& options) {
  if (options.encoderThreads < 1 || options.encoderThreads > 64) {
    return Error{"frame sink: encoder threads " + std::to_string(options.encoderThreads) +
                 " is not in 1..64"};
  }
  if (options.queueCapacity < 1) return Error{"frame sink: queue capacity must be at least 1"};
  if (auto writable = checkWritable(options.dir); !writable) return writable.error();
  const std::filesystem::path indexPath = options.dir / "index.jsonl";
  std::ofstream index(indexPath, std::ios::out | std::ios::trunc);
  if (!index) return Error{indexPath.string() + ": cannot open for writing"};
  return std::unique_ptr<FrameSink>(new FrameSink(options, std::move(index)));
}

FrameSink::FrameSink(FrameSinkOptions options, std::ofstream index)
    : options_(std::move(options)), index_(std::move(index)) {
  for (int i = 0; i < options_.encoderThreads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

FrameSink::~FrameSink() {
  (void)finish();
}

Status FrameSink::submit(Image image, FrameInfo info, std::unique_ptr<ImageFinisher> finisher) {
  std::unique_lock lock(mutex_);
  queueChanged_.wait(lock, [&] {
    return firstError_ || finished_ ||
           queue_.size() < static_cast<std::size_t>(options_.queueCapacity);
  });
  if (firstError_) return *firstError_;
  if (finished_) return Error{"frame sink: submit after finish()"};
  queue_.push_back(Job{nextSequence_++, std::move(image), std::move(info), std::move(finisher)});
  queueChanged_.notify_all();
  return Ok{};
}

void FrameSink::workerLoop() {
  PngEncoder encoder;  // this thread's: its compressor and buffers serve every frame
  for (;;) {
    std::unique_lock lock(mutex_);
    queueChanged_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping and drained
    Job job = std::move(queue_.front());
    queue_.pop_front();
    queueChanged_.notify_all();
    lock.unlock();
    finishInTurn(job);
    lock.lock();
    const bool skip = firstError_.has_value();
    lock.unlock();
    const Status status = skip ? Status(*firstError_) : writeFrame(job, encoder);
    complete(std::move(job), status);
  }
}

void FrameSink::finishInTurn(Job& job) {
  std::unique_lock lock(mutex_);
  queueChanged_.wait(lock, [&] { return nextFinished_ == job.sequence; });
  const bool skip = firstError_.has_value();
  lock.unlock();
  if (job.finisher && !skip) job.finisher->finish(job.image);
  job.finisher.reset();  // its batches go back to the renderer now, not after the encode
  lock.lock();
  ++nextFinished_;
  queueChanged_.notify_all();
}

Status FrameSink::writeFrame(const Job& job, PngEncoder& encoder) const {
  auto png = encoder.encode(job.image, options_.png);
  if (!png) return png.error();
  return writeFileAtomically(options_.dir / fileNameFor(job.info.cycle), *png,
                             options_.fsyncEachFile);
}

Image FrameSink::takeSpareImage() {
  std::lock_guard lock(mutex_);
  if (spares_.empty()) return Image{};
  Image spare = std::move(spares_.back());
  spares_.pop_back();
  return spare;
}

// A full disk can cut a line short: the index is cut back to its last whole line, so every
// line a reader finds names a finished PNG, and nothing is indexed after the failure.
void FrameSink::appendIndexLine(const FrameInfo& info) {
  const std::string line = indexLine(fileNameFor(info.cycle), info) + '\n';
  errno = 0;
  index_ << line;
  index_.flush();
  if (index_) {
    indexBytes_ += line.size();
    return;
  }
  const int error = errno;
  indexClosed_ = true;
  index_.close();
  const std::filesystem::path path = options_.dir / "index.jsonl";
  std::error_code ec;
  std::filesystem::resize_file(path, indexBytes_, ec);
  if (!firstError_) {
    firstError_ = Error{path.string() +
                        ": write failed: " + (error != 0 ? std::strerror(error) : "unknown error") +
                        "; the index keeps the " + std::to_string(nextIndexed_) + " frames before"};
  }
}

void FrameSink::complete(Job job, const Status& status) {
  std::lock_guard lock(mutex_);
  if (!status && !firstError_) firstError_ = status.error();
  done_[job.sequence] = status ? std::optional<FrameInfo>(std::move(job.info)) : std::nullopt;
  if (spares_.size() < static_cast<std::size_t>(options_.queueCapacity)) {
    spares_.push_back(std::move(job.image));
  }
  // Index lines go out strictly in submission order, up to the first failed frame.
  while (!done_.empty() && done_.begin()->first == nextIndexed_) {
    const auto& entry = done_.begin()->second;
    if (!entry) indexClosed_ = true;  // nothing after a failed frame is indexed
    if (entry && !indexClosed_) appendIndexLine(*entry);
    done_.erase(done_.begin());
    ++nextIndexed_;
  }
  queueChanged_.notify_all();
}

Status FrameSink::drain() {
  std::unique_lock lock(mutex_);
  queueChanged_.wait(lock, [&] { return nextIndexed_ == nextSequence_; });
  if (firstError_) return *firstError_;
  return Ok{};
}

Status FrameSink::finish() {
  {
    std::lock_guard lock(mutex_);
    if (!finished_) {
      finished_ = true;
      stopping_ = true;
    }
    queueChanged_.notify_all();
  }
  for (auto& worker : workers_) {
    if (worker.joinable()) worker.join();
  }
  workers_.clear();
  index_.close();
  std::lock_guard lock(mutex_);
  if (firstError_) return *firstError_;
  return Ok{};
}

}  // namespace scorpius::render
