#include "render/cpu_passes.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <utility>

#include "render/gl_framebuffer.h"

namespace scorpius::render {
namespace {

constexpr int kBandRows = GlFramebuffer::kBandRows;
constexpr int kChunkRows = GlFramebuffer::kReadRows;

// Alpha 255 on rows [begin, end): the frame is opaque whatever the field's marker alpha was.
void makeOpaque(Image& image, int begin, int end) {
  std::uint8_t* p = image.rgba.data() + image.pixelOffset(0, begin);
  std::uint8_t* const last = image.rgba.data() + image.pixelOffset(0, end);
  constexpr std::uint32_t kAlpha = 0xFF000000U;  // byte 3 of a little-endian RGBA word
  static_assert(std::endian::native == std::endian::little);
  // Four pixels a step in straight-line code, which GCC's -O2 turns into one vector OR (its
  // cheap vectoriser leaves a plain loop with a remainder scalar). Rows hold 4-pixel groups
  // whenever the width is a multiple of 4; the tail takes the rest.
  for (; last - p >= 16; p += 16) {
    std::array<std::uint32_t, 4> words{};
    std::memcpy(words.data(), p, 16);
    for (std::uint32_t& w : words) w |= kAlpha;
    std::memcpy(p, words.data(), 16);
  }
  for (; p < last; p += 4) p[3] = 255;
}

}  // namespace

std::unique_ptr<FrameBatches> BatchPool::take() {
  std::lock_guard lock(mutex_);
  if (spare_.empty()) return std::make_unique<FrameBatches>();
  std::unique_ptr<FrameBatches> batches = std::move(spare_.back());
  spare_.pop_back();
  return batches;
}

void BatchPool::give(std::unique_ptr<FrameBatches> batches) {
  constexpr std::size_t kMostKept = 8;  // more than the frames a sink holds in flight
  std::lock_guard lock(mutex_);
  if (batches != nullptr && spare_.size() < kMostKept) spare_.push_back(std::move(batches));
}

void CpuPasses::beginFrame(int width, int height) const {
  if (labels) labelTiles->beginFrame(width, height);
  if (screen) screenTiles->beginFrame(width, height);
}

void CpuPasses::readBand(Image& image, int begin, int end, bool deferred) {
  const auto finishBands = [&](int first, int last) {
    for (int band = first; band < last; band += kBandRows) {
      const int bandEnd = std::min(last, band + kBandRows);
      if (!deferred && labels) labels->drawRows(image, band, bandEnd);
      if (!deferred && screen) screen->drawRows(image, band, bandEnd);
      makeOpaque(image, band, bandEnd);
    }
  };
  if (!ground) {
    finishBands(begin, end);
    return;
  }
  if (end - groundDone_ < kChunkRows && end < image.height) return;
  ground->drawRows(image, groundDone_, end);
  finishBands(groundDone_, end);
  groundDone_ = end;
}

void CpuPasses::labelsAndScreen(Image& image) const {
  beginFrame(image.width, image.height);
  for (int band = 0; band < image.height; band += kBandRows) {
    const int end = std::min(image.height, band + kBandRows);
    if (labels) labels->drawRows(image, band, end);
    if (screen) screen->drawRows(image, band, end);
  }
}

FrameFinisher::FrameFinisher(CpuPasses passes, std::unique_ptr<FrameBatches> batches,
                             std::shared_ptr<BatchPool> pool)
    : passes_(std::move(passes)), batches_(std::move(batches)), pool_(std::move(pool)) {}

FrameFinisher::~FrameFinisher() {
  passes_ = CpuPasses{};  // the compositors point into the batches: they go first
  if (pool_) pool_->give(std::move(batches_));
}

void FrameFinisher::finish(Image& image) {
  passes_.labelsAndScreen(image);
}

}  // namespace scorpius::render
