#pragma once

#include <functional>
#include <string>

#include "geometry/worker_threads.h"
#include "scene/scene.h"
#include "scene/scene_description.h"

namespace flypath::scene {

// Called after each object is built: (index, count, the built object).
using BuildProgress = std::function<void(size_t, size_t, const SceneObject&)>;

// Tessellates the patches, loads the meshes and makes the primitives of `description`, applies
// the transforms, and checks every mesh (no NaN, no degenerate triangle reaches a renderer).
// Throws Error located at the object's entry in the scene file. The parallel parts
// (tessellation, mesh files, mesh checks) run on `workers` (a command's --threads), or on all
// cores without them.
Scene buildScene(const SceneDescription& description, const BuildProgress& progress = {},
                 geometry::WorkerThreads* workers = nullptr);

// Frees every object's triangles (the renderer holds its own single-precision copy in
// Embree's buffers once it is built, so a render need not keep both). Names, materials,
// exact spheres and deviations stay.
void releaseMeshes(Scene& scene);

}  // namespace flypath::scene
