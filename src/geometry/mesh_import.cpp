#include "geometry/mesh_import.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/mat4x4.hpp>

#include "core/error.h"
#include "geometry/gltf_facts.h"
#include "geometry/obj_reader.h"
#include "geometry/ply_header.h"
#include "geometry/ply_reader.h"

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
// `worldFromMesh`, when given, places the mesh first (a node's world transform).
void appendAssimpMesh(const aiMesh& source, TriangleMesh& out, bool yUpToZUp = false,
                      const glm::dmat4* worldFromMesh = nullptr) {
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
  if (worldFromMesh) transformMesh(part, *worldFromMesh);
  if (yUpToZUp) {
    // Blender's glTF importer: (x, y, z) -> (x, -z, y), a rotation (determinant +1).
    for (glm::dvec3& p : part.positions) p = glm::dvec3(p.x, -p.z, p.y);
    for (glm::dvec3& n : part.normals) n = glm::dvec3(n.x, -n.z, n.y);
  }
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

namespace {
// Checks the file (a glTF's JSON too, into `facts` when given) and parses it with Assimp;
// the scene lives as long as `importer`. With `keepNodes` the meshes stay in their nodes'
// coordinates (the node tree is the caller's); otherwise every node's transform is applied.
const aiScene* readScene(Assimp::Importer& importer, const std::filesystem::path& file,
                         const SourceLoc& loc, GltfFacts* facts = nullptr, bool keepNodes = false);
// Checks that the file is there, a regular file, readable, of a known kind.
void checkMeshFile(const std::filesystem::path& file, const SourceLoc& loc);
// OBJ and PLY are read by flypath's own readers (geometry/obj_reader.h, ply_reader.h), many
// times faster than Assimp; Assimp reads the rest.
bool ownReader(const std::filesystem::path& file) {
  const std::string extension = lowerExtension(file);
  return extension == ".obj" || extension == ".ply";
}
ImportedModel readOwn(const std::filesystem::path& file, const SourceLoc& loc, bool byMaterial,
                      bool yUpToZUp) {
  checkMeshFile(file, loc);
  return lowerExtension(file) == ".obj" ? readObjFile(file, loc, byMaterial, yUpToZUp)
                                        : readPlyFile(file, loc, yUpToZUp);
}
}  // namespace

ImportedMesh importMesh(const std::filesystem::path& file, const SourceLoc& where) {
  const SourceLoc loc = where.file.empty() ? SourceLoc{file.string(), 0, 0} : where;
  if (ownReader(file)) {
    ImportedModel model = readOwn(file, loc, false, false);
    return ImportedMesh{std::move(model.parts.front().mesh), model.repair};
  }
  std::string quoted = "'";
  quoted.append(file.string()).append("'");
  Assimp::Importer importer;
  const aiScene* scene = readScene(importer, file, loc);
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

namespace {

double clampUnit(double v) {
  return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}

// A texture an embedded image of the file refers to ("*0"), written once to the temporary
// folder under a name made from its bytes.
std::string embeddedTexturePath(const aiTexture& texture) {
  if (texture.mHeight != 0) return {};  // raw texels: not written by glTF importers
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(texture.pcData);
  const std::size_t size = texture.mWidth;
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  // The hint comes from the file (a glTF image's mimeType): letters and digits only.
  std::string hint;
  for (const char* c = texture.achFormatHint; *c != '\0' && c < texture.achFormatHint + 8; ++c)
    if (std::isalnum(static_cast<unsigned char>(*c))) hint += *c;
  if (hint.empty()) hint = "png";
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "flypath-textures";
  std::filesystem::create_directories(folder);
  char name[64];
  std::snprintf(name, sizeof name, "%016llx.%s", static_cast<unsigned long long>(hash),
                hint.c_str());
  const std::filesystem::path path = folder / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const std::filesystem::path temporary = folder / (std::string(name) + ".tmp");
    std::ofstream(temporary, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes), std::streamsize(size));
    std::filesystem::rename(temporary, path, ec);
  }
  return path.string();
}

// The file a material's texture of `type` names (the first of `types` it has), resolved
// against the mesh file's folder or written out when embedded; empty when it names none.
// Throws Error at `loc` for a texture file that does not exist.
std::string texturePath(const aiScene& scene, const aiMaterial& source,
                        std::initializer_list<aiTextureType> types,
                        const std::filesystem::path& file, const SourceLoc& loc,
                        const std::string& materialName) {
  aiString texture;
  bool found = false;
  for (const aiTextureType type : types)
    if (source.GetTexture(type, 0, &texture) == AI_SUCCESS) {
      found = true;
      break;
    }
  if (!found) return {};
  const std::string reference = texture.C_Str();
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(texture.C_Str()))
    return embeddedTexturePath(*embedded);
  const std::filesystem::path path = resolveMeshPath(file, reference);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(loc, "the mesh file '" + file.string() + "': material '" + materialName +
                         "' names the texture '" + reference +
                         "', which does not exist "
                         "(looked for " +
                         path.string() + "; texture paths are relative to the mesh file)");
  return path.string();
}

// `facts`: the glTF JSON's own entry for this material, or null (OBJ, PLY).
ImportedMaterial importMaterial(const aiScene& scene, const aiMaterial& source,
                                const std::filesystem::path& file, const SourceLoc& loc,
                                const GltfMaterialFacts* facts) {
  ImportedMaterial material;
  aiString name;
  if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();
  aiColor4D color;
  if (source.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
      source.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS)
    material.color = glm::dvec3(clampUnit(color.r), clampUnit(color.g), clampUnit(color.b));
  ai_real value;
  const bool gltf = source.Get(AI_MATKEY_METALLIC_FACTOR, value) == AI_SUCCESS;
  if (gltf) {
    material.metallic = clampUnit(value);
    material.roughness = 1.0;
    if (source.Get(AI_MATKEY_ROUGHNESS_FACTOR, value) == AI_SUCCESS)
      material.roughness = clampUnit(value);
  }
  aiColor3D emissive;
  if (source.Get(AI_MATKEY_COLOR_EMISSIVE, emissive) == AI_SUCCESS)
    material.emission = glm::dvec3(std::max(0.0f, emissive.r), std::max(0.0f, emissive.g),
                                   std::max(0.0f, emissive.b));
  if (facts) {
    material.name = facts->name;  // Assimp read the tag in its place
    // The JSON's own values: Assimp 5.2 converts texture transforms to its own convention
    // and may or may not apply the emissive strength.
    if (std::isfinite(facts->emissiveStrength) && facts->emissiveStrength > 0.0)
      material.emission *= facts->emissiveStrength;
    material.alpha = clampUnit(facts->baseColorFactor.w);
    material.alphaMode = facts->alphaMode;
    material.alphaCutoff = std::isfinite(facts->alphaCutoff) ? facts->alphaCutoff : 0.5;
    material.doubleSided = facts->doubleSided;
    material.normalScale = std::isfinite(facts->normalScale) ? facts->normalScale : 1.0;
    material.colorTransform = facts->baseColor;
    material.metallicRoughnessTransform = facts->metallicRoughness;
    material.normalTransform = facts->normal;
    material.emissionTransform = facts->emissive;
  } else {
    float strength = 1.0f;
    if (source.Get(AI_MATKEY_EMISSIVE_INTENSITY, strength) == AI_SUCCESS && strength > 0.0f)
      material.emission *= double(strength);
  }
  material.colorTexture = texturePath(
      scene, source, {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}, file, loc, material.name);
  if (gltf) {
    material.metallicRoughnessTexture = texturePath(
        scene, source, {aiTextureType_UNKNOWN, aiTextureType_METALNESS}, file, loc, material.name);
    material.normalTexture =
        texturePath(scene, source, {aiTextureType_NORMALS}, file, loc, material.name);
    material.emissionTexture =
        texturePath(scene, source, {aiTextureType_EMISSIVE}, file, loc, material.name);
  }
  return material;
}

// The file's materials that some mesh uses, as ImportedMaterials; materialOf[m] is the index
// of Assimp's material m among them, or -1 (unused, or Assimp's placeholder for none).
void importMaterials(const aiScene& scene, const std::filesystem::path& file, const SourceLoc& loc,
                     const GltfFacts& facts, ImportedModel& model, std::vector<int>& materialOf) {
  std::vector<bool> used(scene.mNumMaterials, false);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    if (scene.mMeshes[m] && scene.mMeshes[m]->mMaterialIndex < scene.mNumMaterials)
      used[scene.mMeshes[m]->mMaterialIndex] = true;
  materialOf.assign(scene.mNumMaterials, -1);
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    const aiMaterial* source = scene.mMaterials[m];
    aiString name;
    if (source == nullptr || !used[m] ||
        (source->Get(AI_MATKEY_NAME, name) == AI_SUCCESS &&
         std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME))
      continue;
    // The file's own entry, by the tag readScene gave it (Assimp's placeholder for
    // primitives without a material has none).
    const int index =
        source->Get(AI_MATKEY_NAME, name) == AI_SUCCESS ? gltfMaterialIndex(name.C_Str()) : -1;
    const GltfMaterialFacts* own = index >= 0 && std::size_t(index) < facts.materials.size()
                                       ? &facts.materials[std::size_t(index)]
                                       : nullptr;
    materialOf[m] = int(model.materials.size());
    model.materials.push_back(importMaterial(scene, *source, file, loc, own));
  }
}

// Drops what cannot be rendered from each part, counts it, and keeps the non-empty parts.
void finishParts(std::vector<MeshPart>& parts, ImportedModel& model,
                 const std::filesystem::path& file, const SourceLoc& loc) {
  const std::string quoted = "'" + file.string() + "'";
  std::size_t before = 0;
  for (MeshPart& part : parts) {
    TriangleMesh& mesh = part.mesh;
    if (mesh.triangles.empty()) continue;
    before += mesh.triangles.size();
    const MeshRepair repair = removeDegenerateTriangles(mesh);
    model.repair.removedTriangles += repair.removedTriangles;
    model.repair.repairedNormals += repair.repairedNormals;
    model.repair.repairedUvs += repair.repairedUvs;
    model.repair.removedVertices += repair.removedVertices;
    if (mesh.triangles.empty()) continue;
    mesh.name = file.stem().string();
    model.parts.push_back(std::move(part));
  }
  if (before == 0)
    throw Error(loc, "the mesh file " + quoted +
                         " holds no triangles (only points or lines, or nothing); a mesh "
                         "needs faces");
  if (model.parts.empty())
    throw Error(loc, "the mesh file " + quoted + " holds no valid triangle: all " +
                         std::to_string(before) + " are degenerate or have non-finite vertices");
}

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  // Assimp's matrices are row-major (a1 ... a4 the first row); GLM's are column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                    m.b4, m.c4, m.d4);
}

}  // namespace

ImportedModel importModel(const std::filesystem::path& file, const SourceLoc& where,
                          bool yUpToZUp) {
  const SourceLoc loc = where.file.empty() ? SourceLoc{file.string(), 0, 0} : where;
  if (ownReader(file)) return readOwn(file, loc, true, yUpToZUp);
  Assimp::Importer importer;
  GltfFacts facts;
  const aiScene* scene = readScene(importer, file, loc, &facts);
  ImportedModel model;
  std::vector<int> materialOf;
  importMaterials(*scene, file, loc, facts, model, materialOf);
  // One part per material of the file, then one for meshes that name none.
  std::vector<MeshPart> parts(scene->mNumMaterials + 1);
  for (unsigned m = 0; m <= scene->mNumMaterials; ++m)
    parts[m].material = m < scene->mNumMaterials ? materialOf[m] : -1;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh == nullptr) continue;
    const unsigned material =
        mesh->mMaterialIndex < scene->mNumMaterials ? mesh->mMaterialIndex : scene->mNumMaterials;
    appendAssimpMesh(*mesh, parts[material].mesh, yUpToZUp);
  }
  finishParts(parts, model, file, loc);
  return model;
}

std::vector<ReferencedFile> meshFileReferences(const std::filesystem::path& file) {
  const std::string extension = lowerExtension(file);
  if (extension == ".obj") return objReferencedFiles(file);
  if (isGltfFile(file)) return gltfReferencedFiles(file);
  return {};
}

ImportedModel importGltfScene(const std::filesystem::path& file, const SourceLoc& where,
                              bool yUpToZUp) {
  const SourceLoc loc = where.file.empty() ? SourceLoc{file.string(), 0, 0} : where;
  if (!isGltfFile(file))
    throw Error(loc, "the glTF file '" + file.string() +
                         "' is not a .gltf or .glb file; a gltf object takes glTF 2.0 files (use "
                         "type: mesh for OBJ and PLY)");
  Assimp::Importer importer;
  GltfFacts facts;
  const aiScene* scene = readScene(importer, file, loc, &facts, /*keepNodes=*/true);
  ImportedModel model;
  std::vector<int> materialOf;
  importMaterials(*scene, file, loc, facts, model, materialOf);

  // Depth first from the root, each node's world transform the parent's times its own.
  std::vector<MeshPart> parts;
  int unnamed = 0;
  const auto visit = [&](const auto& self, const aiNode& node, const glm::dmat4& parent) -> void {
    const glm::dmat4 world = parent * toGlm(node.mTransformation);
    std::string name = node.mName.C_Str();
    if (name.empty()) name = "node " + std::to_string(unnamed++);
    // The meshes of this node, one part per material, in the order the node lists them.
    std::vector<MeshPart> own;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      if (node.mMeshes[k] >= scene->mNumMeshes || scene->mMeshes[node.mMeshes[k]] == nullptr)
        continue;
      const aiMesh& mesh = *scene->mMeshes[node.mMeshes[k]];
      const int material =
          mesh.mMaterialIndex < scene->mNumMaterials ? materialOf[mesh.mMaterialIndex] : -1;
      auto it = std::find_if(own.begin(), own.end(),
                             [&](const MeshPart& p) { return p.material == material; });
      if (it == own.end()) {
        own.push_back(MeshPart{TriangleMesh{}, material, name});
        it = own.end() - 1;
      }
      appendAssimpMesh(mesh, it->mesh, yUpToZUp, &world);
    }
    for (MeshPart& part : own) parts.push_back(std::move(part));
    for (unsigned c = 0; c < node.mNumChildren; ++c)
      if (node.mChildren[c]) self(self, *node.mChildren[c], world);
  };
  if (scene->mRootNode) visit(visit, *scene->mRootNode, glm::dmat4(1.0));
  finishParts(parts, model, file, loc);
  return model;
}

namespace {

void checkMeshFile(const std::filesystem::path& file, const SourceLoc& loc) {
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
    // Assimp hangs on some malformed PLY headers (geometry/ply_header.h): check it first.
    if (extension == ".ply")
      if (auto problem = plyHeaderProblem(probe))
        throw Error(loc, "cannot load the mesh file " + quoted + ": " + *problem);
  }
}

// Assimp's file system, but for one file, whose bytes it is given (a glTF with its materials
// tagged: gltf_facts.h); the files it refers to (buffers, images) are read from disk.
class TaggedFileSystem : public Assimp::DefaultIOSystem {
 public:
  TaggedFileSystem(std::string path, std::string bytes)
      : path_(std::move(path)), bytes_(std::move(bytes)) {}
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (file != nullptr && ComparePaths(file, path_.c_str()))
      return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(bytes_.data()),
                                        bytes_.size());
    return DefaultIOSystem::Open(file, mode);
  }

 private:
  std::string path_;
  std::string bytes_;
};

const aiScene* readScene(Assimp::Importer& importer, const std::filesystem::path& file,
                         const SourceLoc& loc, GltfFacts* facts, bool keepNodes) {
  checkMeshFile(file, loc);
  std::string quoted = "'";
  quoted.append(file.string()).append("'");
  // A glTF's JSON first: its syntax errors located in the file, and extensions that would
  // change the geometry refused rather than misread.
  if (isGltfFile(file)) {
    GltfFacts read = readGltfFacts(file, loc);
    // Assimp reads the checked document, the materials under their tags so they can be told
    // apart (the importer owns the file system).
    importer.SetIOHandler(new TaggedFileSystem(file.string(), std::move(read.taggedFile)));
    if (facts) *facts = std::move(read);
  }

  // Parse and post-process.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType |
                         (keepNodes ? 0u : unsigned(aiProcess_PreTransformVertices)) |
                         aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                         aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(file.string(), flags);
  if (scene == nullptr) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "unknown error";
    throw Error(loc, "cannot load the mesh file " + quoted + ": " + reason);
  }

  return scene;
}

}  // namespace

}  // namespace flypath::geometry
