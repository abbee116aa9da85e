#include "geometry/mesh_file_text.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include "core/error.h"

namespace flypath::geometry::mesh_text {

std::string readWholeFile(const std::filesystem::path& file, const SourceLoc& loc) {
  const std::string quoted = "'" + file.string() + "'";
  std::FILE* in = std::fopen(file.c_str(), "rb");
  if (in == nullptr) {
    const int error = errno;
    throw IoError(loc, "cannot read the mesh file " + quoted + ": " + std::strerror(error));
  }
  std::string bytes;
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec) bytes.resize(std::size_t(size));
  std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), in);
  // A file that grew meanwhile (or whose size was unknown) is read to its end.
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, in)) > 0;) {
    bytes.resize(got);
    bytes.append(buffer, n);
    got = bytes.size();
  }
  const bool failed = std::ferror(in) != 0;
  const int error = errno;
  std::fclose(in);
  if (failed)
    throw IoError(loc, "cannot read the mesh file " + quoted + ": " + std::strerror(error));
  bytes.resize(got);
  return bytes;
}

std::vector<std::pair<std::size_t, std::size_t>> lineChunks(std::string_view text,
                                                            std::size_t count) {
  std::vector<std::pair<std::size_t, std::size_t>> chunks;
  count = std::max<std::size_t>(count, 1);
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= count && begin < text.size(); ++i) {
    std::size_t end = i == count ? text.size() : text.size() * i / count;
    if (end < begin) end = begin;
    if (end < text.size()) {
      const std::size_t newline = text.find('\n', end);
      end = newline == std::string_view::npos ? text.size() : newline + 1;
    }
    if (end > begin) chunks.emplace_back(begin, end);
    begin = end;
  }
  if (chunks.empty()) chunks.emplace_back(0, text.size());
  return chunks;
}

std::size_t chunkCountFor(std::size_t bytes) {
  const std::size_t threads = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
  return std::clamp<std::size_t>(bytes / (256 * 1024), 1, 4 * threads);
}

void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body) {
  std::vector<std::exception_ptr> errors(count);
  // TBB's threads of the calling arena (geometry/worker_threads.h): --threads bounds them, and
  // they are started once, not per file. Each piece's result depends on the piece alone.
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, count, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) try {
            body(i);
          } catch (...) {
            errors[i] = std::current_exception();
          }
      },
      tbb::simple_partitioner());
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

void throwAt(const SourceLoc& loc, const std::filesystem::path& file, std::size_t line,
             std::size_t column, const std::string& message) {
  std::string where = "line " + std::to_string(line);
  if (column > 0) where += ", column " + std::to_string(column);
  throw Error(loc, "cannot load the mesh file '" + file.string() + "': " + where + ": " + message);
}

void finishModel(ImportedModel& model, const std::filesystem::path& file, const SourceLoc& loc,
                 std::size_t trianglesRead) {
  const std::string quoted = "'" + file.string() + "'";
  if (trianglesRead == 0)
    throw Error(loc, "the mesh file " + quoted +
                         " holds no triangles (only points or lines, or nothing); a mesh "
                         "needs faces");
  std::vector<MeshPart> kept;
  for (MeshPart& part : model.parts) {
    TriangleMesh& mesh = part.mesh;
    if (mesh.triangles.empty()) continue;
    mesh.name = file.stem().string();
    const MeshRepair repair = removeDegenerateTriangles(mesh);
    // Normals from the faces that remain, as Assimp's smooth normals are.
    if (mesh.normals.empty() && !mesh.triangles.empty()) computeVertexNormals(mesh);
    model.repair.removedTriangles += repair.removedTriangles;
    model.repair.repairedNormals += repair.repairedNormals;
    model.repair.repairedUvs += repair.repairedUvs;
    model.repair.removedVertices += repair.removedVertices;
    if (!mesh.triangles.empty()) kept.push_back(std::move(part));
  }
  model.parts = std::move(kept);
  if (model.parts.empty())
    throw Error(loc, "the mesh file " + quoted + " holds no valid triangle: all " +
                         std::to_string(trianglesRead) +
                         " are degenerate or have non-finite vertices");
}

}  // namespace flypath::geometry::mesh_text
