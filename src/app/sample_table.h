#pragma once

// The per-frame table of `flypath sample`: CSV with the header
// frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed (full double precision, %.17g), or JSON with
// the same fields per frame plus the path's summary. The interchange format for other tools.

#include <ostream>
#include <string>

#include "path/frame_sampler.h"

namespace flypath::app {

inline constexpr const char* kSampleCsvHeader = "frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed,fov";

void writeSampleCsv(std::ostream& out, const path::SampledPath& sampled);
void writeSampleJson(std::ostream& out, const path::SampledPath& sampled,
                     const path::CameraPath& path, const std::string& pathFile);

// A short human-readable summary of a sampled path, as `flypath check` prints it.
std::string describeSummary(const path::SampledPath& sampled, const path::CameraPath& path,
                            const std::string& pathFile);

// "0, 1, 2, 240" or "0-120, 240" style list of frame numbers (runs collapsed), at most
// `maxItems` items followed by "...".
std::string frameList(const std::vector<int>& frames, size_t maxItems = 8);

}  // namespace flypath::app
