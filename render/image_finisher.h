#pragma once
// ImageFinisher: work an image still needs before it is encoded, run by FrameSink's worker
// (render/frame_sink.h) so that the thread which made the image can go on with the next one.
// The renderer's CPU passes are one (render/cpu_passes.h).

#include "render/image.h"

namespace scorpius::render {

class ImageFinisher {
 public:
  ImageFinisher() = default;
  virtual ~ImageFinisher() = default;
  ImageFinisher(const ImageFinisher&) = delete;
  ImageFinisher& operator=(const ImageFinisher&) = delete;

  virtual void finish(Image& image) = 0;
};

}  // namespace scorpius::render
