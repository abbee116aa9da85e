#include "geometry/mesh_import.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/error.h"

namespace flypath::geometry {

namespace {

std::string lowerExtension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// The mesh's triangles appended to `out` (Assimp meshes after aiProcess_Triangulate and
// aiProcess_SortByPType hold only triangles; anything else is skipped).
void appendAssimpMesh(const aiMesh& source, TriangleMesh& out) {
  if (!(source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;
  TriangleMesh part;
  part.positions.reserve(source.mNumVertices);
  for (unsigned i = 0; i < source.mNumVertices; ++i) {
    const aiVector3D& p = source.mVertices[i];
    part.positions.push_back(glm::dvec3(p.x, p.y, p.z));
  }
  if (source.HasNormals())
    for (unsigned i = 0; i < source.mNumVertices; ++i) {
      const aiVector3D& n = source.mNormals[i];
      part.normals.push_back(glm::dvec3(n.x, n.y, n.z));
    }
  if (source.HasTextureCoords(0))
    for (unsigned i = 0; i < source.mNumVertices; ++i) {
      const aiVector3D& t = source.mTextureCoords[0][i];
      part.uvs.push_back(glm::dvec2(t.x, t.y));
    }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;
    part.triangles.push_back(glm::uvec3(face.mIndices[0], face.mIndices[1], face.mIndices[2]));
  }
  if (part.normals.empty()) computeVertexNormals(part);
  appendMesh(out, part);
}

}  // namespace

std::vector<std::string> importableExtensions() {
  Assimp::Importer importer;
  std::vector<std::string> extensions;
  for (const char* extension : {".obj", ".ply", ".gltf", ".glb"})
    if (importer.IsExtensionSupported(extension)) extensions.push_back(extension);
  return extensions;
}

std::filesystem::path resolveMeshPath(const std::filesystem::path& sceneFile,
                                      const std::filesystem::path& meshPath) {
  if (meshPath.is_absolute()) return meshPath;
  return sceneFile.parent_path() / meshPath;
}

ImportedMesh importMesh(const std::filesystem::path& file, const SourceLoc& where) {
  const SourceLoc loc = where.file.empty() ? SourceLoc{file.string(), 0, 0} : where;
  std::string quoted = "'";
  quoted.append(file.string()).append("'");

  // The file itself: there, a regular file, readable, of a known kind.
  std::error_code code;
  const std::filesystem::file_status status = std::filesystem::status(file, code);
  if (!std::filesystem::exists(status))
    throw Error(loc, "the mesh file " + quoted +
                         " does not exist; mesh paths are relative to the scene file");
  if (!std::filesystem::is_regular_file(status))
    throw Error(loc, "the mesh file " + quoted + " is not a regular file (a folder?)");
  const std::vector<std::string> extensions = importableExtensions();
  const std::string extension = lowerExtension(file);
  if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
    throw Error(loc, "the mesh file " + quoted + " has the extension '" + extension +
                         "'; mesh files must be one of " + joined(extensions));
  {
    std::ifstream probe(file, std::ios::binary);
    if (!probe) {
      const int error = errno;
      throw IoError(loc, "cannot read the mesh file " + quoted + ": " + std::strerror(error));
    }
  }

  // Parse and post-process.
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType |
                         aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(file.string(), flags);
  if (scene == nullptr) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "unknown error";
    throw Error(loc, "cannot load the mesh file " + quoted + ": " + reason);
  }

  ImportedMesh result;
  result.mesh.name = file.stem().string();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    if (scene->mMeshes[m] != nullptr) appendAssimpMesh(*scene->mMeshes[m], result.mesh);
  result.mesh.name = file.stem().string();
  if (result.mesh.triangles.empty())
    throw Error(loc, "the mesh file " + quoted +
                         " holds no triangles (only points or lines, or nothing); a mesh "
                         "needs faces");
  const std::size_t before = result.mesh.triangles.size();
  result.repair = removeDegenerateTriangles(result.mesh);
  if (result.mesh.triangles.empty())
    throw Error(loc, "the mesh file " + quoted + " holds no valid triangle: all " +
                         std::to_string(before) + " are degenerate or have non-finite vertices");
  return result;
}

}  // namespace flypath::geometry
