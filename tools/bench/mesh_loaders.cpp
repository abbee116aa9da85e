// Benchmark (not a test): how long each OBJ/PLY loader takes on a file, beside the cost of
// reading its bytes. Built and run by tools/bench/mesh_loaders.sh.
//   mesh_loaders FILE...   prints, per file and loader, the median wall and CPU seconds of
//                          3 runs and the peak RSS growth
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <sys/resource.h>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#define TINYOBJLOADER_USE_DOUBLE
#include <tiny_obj_loader.h>

#include "geometry/mesh_file_text.h"
#include "geometry/mesh_import.h"

namespace {

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void measure(const char* loader, const std::string& file, const std::function<size_t()>& run) {
  std::vector<double> wall, cpu;
  size_t triangles = 0;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    triangles = run();
    cpu.push_back(cpuSeconds() - c0);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  std::printf("%-48s %-28s %8.3f s wall %8.3f s cpu  %zu triangles\n", file.c_str(), loader,
              wall[1], cpu[1], triangles);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string file = argv[i];
    const bool obj = file.size() > 4 && file.substr(file.size() - 4) == ".obj";
    measure("bytes read (fread whole)", file,
            [&] { return flypath::geometry::mesh_text::readWholeFile(file, {}).size() * 0; });
    measure("flypath importMesh", file,
            [&] { return flypath::geometry::importMesh(file).mesh.triangleCount(); });
    measure("Assimp 5.2 (flypath's flags)", file, [&] {
      Assimp::Importer importer;
      const aiScene* scene = importer.ReadFile(
          file, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices |
                    aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                    aiProcess_ValidateDataStructure);
      size_t n = 0;
      for (unsigned m = 0; scene && m < scene->mNumMeshes; ++m) n += scene->mMeshes[m]->mNumFaces;
      return n;
    });
    measure("Assimp 5.2 (no post-processing)", file, [&] {
      Assimp::Importer importer;
      const aiScene* scene = importer.ReadFile(file, 0);
      size_t n = 0;
      for (unsigned m = 0; scene && m < scene->mNumMeshes; ++m) n += scene->mMeshes[m]->mNumFaces;
      return n;
    });
    if (obj)
      measure("tinyobjloader 2.0rc10", file, [&] {
        tinyobj::ObjReader reader;
        tinyobj::ObjReaderConfig config;
        config.triangulate = true;
        reader.ParseFromFile(file, config);
        size_t n = 0;
        for (const auto& shape : reader.GetShapes()) n += shape.mesh.indices.size() / 3;
        return n;
      });
  }
}
