#pragma once

// The camera at any time, not only at the frames: for motion blur, where each camera ray
// leaves at its own time inside the shutter interval. It is the camera samplePath would give
// a frame at that time, by the same rules (camera_rules.h): position, target and gaze exactly
// at that time, the up vector carried from the frame before by the same rotation-minimizing
// transport and levelled by the share of the frame's levelling turn that the time has
// reached, the loop's correction and the roll, fov and lens at that time. It is never an
// interpolation between frames, and at a frame's time it is that frame.

#include <optional>
#include <vector>

#include "path/camera_frame.h"
#include "path/camera_path.h"
#include "path/frame_sampler.h"
#include "spline/arc_length.h"

namespace flypath::path {

class PathCameras {
 public:
  // Samples every frame of `path` (samplePath), which must outlive this object. Throws as
  // samplePath does.
  explicit PathCameras(const CameraPath& path);

  const SampledPath& sampled() const { return sampled_; }

  // The camera at `timeSeconds`. An open path holds still before its start and after its end
  // (the camera does not exist there); a closed loop wraps round. frame is the frame at or
  // before the time; timeSeconds the time itself.
  CameraFrame at(double timeSeconds) const;

  // The cameras at `count` (>= 1) instants evenly spread over the shutter of frame `frame`:
  // the interval of shutterFraction (0 ... 1) frame intervals centred on the frame's time,
  // instant k at its time + (shutterFraction / fps) ((k + 0.5) / count - 0.5). With shutter
  // 0 or count 1 the frame itself.
  std::vector<CameraFrame> shutterCameras(int frame, double shutterFraction, int count) const;

 private:
  const CameraPath& path_;
  SampledPath sampled_;
  spline::ArcLengthTable arcLength_;
  std::optional<spline::ArcLengthTable> targetArcLength_;
  double extent_ = 1.0;
  double speedScale_ = 1.0;
};

}  // namespace flypath::path
