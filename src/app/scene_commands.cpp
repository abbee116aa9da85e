// `flypath tessellate`: a scene's objects as triangles, for inspection in any mesh viewer.

#include <chrono>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "app/command_support.h"
#include "app/commands.h"
#include "geometry/mesh_writer.h"
#include "parse/scene_loader.h"

namespace flypath::app {

namespace {

struct TessellateOptions {
  std::string sceneFile;
  std::string output;
  bool ascii = false;
  bool quiet = false;
};

const char* kindName(scene::ObjectKind kind) {
  switch (kind) {
    case scene::ObjectKind::NurbsPatch:
      return "nurbs";
    case scene::ObjectKind::Mesh:
      return "mesh";
    case scene::ObjectKind::Sphere:
      return "sphere";
    case scene::ObjectKind::Plane:
      return "plane";
  }
  return "?";
}

void runTessellate(const TessellateOptions& options) {
  // Check the output's extension before any work, so a typo costs nothing.
  geometry::MeshFileFormat format =
      geometry::meshFileFormatFor(options.output, SourceLoc{options.output, 0, 0});
  if (format == geometry::MeshFileFormat::kPlyBinary && options.ascii)
    format = geometry::MeshFileFormat::kPlyAscii;

  const auto start = std::chrono::steady_clock::now();
  const scene::SceneDescription description = parse::loadSceneDescription(options.sceneFile);
  // The output folder must take the file before the objects are tessellated.
  prepareOutputFolders({options.output}, options.quiet);
  const scene::Scene scene = scene::buildScene(
      description, [&](size_t index, size_t count, const scene::SceneObject& object) {
        if (!options.quiet)
          std::fprintf(stderr, "[%zu/%zu] %s: %zu triangles\n", index + 1, count,
                       object.name.c_str(), object.mesh.triangleCount());
      });
  std::vector<geometry::TriangleMesh> meshes;
  meshes.reserve(scene.objects.size());
  for (const scene::SceneObject& object : scene.objects) meshes.push_back(object.mesh);
  geometry::writeMeshes(options.output, meshes, format);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The table on stdout: one row per object.
  std::fputs(fmt::format("{:<24} {:<7} {:>10} {:>10} {:>14}\n", "object", "kind", "triangles",
                         "vertices", "max deviation")
                 .c_str(),
             stdout);
  size_t triangles = 0;
  for (const scene::SceneObject& object : scene.objects) {
    triangles += object.mesh.triangleCount();
    std::fputs(
        fmt::format("{:<24} {:<7} {:>10} {:>10} {:>14.3g}\n", object.name, kindName(object.kind),
                    object.mesh.triangleCount(), object.mesh.vertexCount(), object.maxDeviation)
            .c_str(),
        stdout);
  }
  if (!options.quiet)
    std::fprintf(stderr, "wrote %zu objects, %zu triangles to %s in %.2f s\n", scene.objects.size(),
                 triangles, options.output.c_str(), seconds);
}

}  // namespace

void registerTessellateCommand(CLI::App& app) {
  auto options = std::make_shared<TessellateOptions>();
  CLI::App* command = app.add_subcommand(
      "tessellate",
      "Write every object of a scene as triangles (NURBS patches tessellated, transforms\n"
      "applied) to an OBJ or PLY file, and print each object's triangle count and measured\n"
      "maximum deviation from the exact surface (scene units).");
  command->add_option("scene", options->sceneFile, "Scene file (scenes/*.yaml)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "Output mesh: .obj (one object per scene object) or .ply")
      ->required();
  command->add_flag("--ascii", options->ascii, "Write PLY as text rather than binary");
  command->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  command->callback([options] { runTessellate(*options); });
}

}  // namespace flypath::app
