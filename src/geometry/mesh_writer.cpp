#include "geometry/mesh_writer.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath::geometry {

namespace {

// Appends x in its shortest round-trip form.
void appendNumber(std::string& out, double x) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
  (void)error;  // 32 characters always suffice for a double
  out.append(buffer, end);
}

void appendNumbers(std::string& out, const char* prefix, std::initializer_list<double> values) {
  out += prefix;
  for (double x : values) {
    out += ' ';
    appendNumber(out, x);
  }
  out += '\n';
}

void checkMeshes(std::span<const TriangleMesh> meshes, const std::filesystem::path& file) {
  for (const TriangleMesh& mesh : meshes) {
    const std::size_t n = mesh.positions.size();
    bool bad = (!mesh.normals.empty() && mesh.normals.size() != n) ||
               (!mesh.uvs.empty() && mesh.uvs.size() != n);
    for (const glm::uvec3& t : mesh.triangles) bad = bad || t.x >= n || t.y >= n || t.z >= n;
    if (bad)
      throw Error(SourceLoc{file.string(), 0, 0},
                  "cannot write mesh '" + mesh.name +
                      "': its attribute arrays or triangle indices are inconsistent");
  }
}

std::string objectName(const TriangleMesh& mesh, std::size_t index) {
  std::string name = mesh.name;
  for (char& c : name)
    if (std::isspace(static_cast<unsigned char>(c)) || std::iscntrl(static_cast<unsigned char>(c)))
      c = '_';
  return name.empty() ? "object" + std::to_string(index) : name;
}

void writeObj(std::ostream& out, std::span<const TriangleMesh> meshes) {
  std::string text = "# written by flypath\n";
  std::size_t offset = 1;  // OBJ indices are 1-based and global
  auto flush = [&] {
    out.write(text.data(), std::streamsize(text.size()));
    text.clear();
  };
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const TriangleMesh& mesh = meshes[m];
    text += "o " + objectName(mesh, m) + '\n';
    for (const glm::dvec3& p : mesh.positions) appendNumbers(text, "v", {p.x, p.y, p.z});
    for (const glm::dvec2& t : mesh.uvs) appendNumbers(text, "vt", {t.x, t.y});
    for (const glm::dvec3& n : mesh.normals) appendNumbers(text, "vn", {n.x, n.y, n.z});
    const bool uvs = !mesh.uvs.empty();
    const bool normals = !mesh.normals.empty();
    for (const glm::uvec3& t : mesh.triangles) {
      text += 'f';
      for (int k = 0; k < 3; ++k) {
        const std::string index = std::to_string(offset + t[k]);
        text += ' ' + index;
        if (uvs || normals) text += '/' + (uvs ? index : std::string());
        if (normals) text += '/' + index;
      }
      text += '\n';
      if (text.size() > (1u << 20)) flush();
    }
    offset += mesh.positions.size();
    flush();
  }
  flush();
}

template <class T>
void appendBinary(std::string& out, T value) {
  if constexpr (std::endian::native == std::endian::big) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    std::reverse(bytes, bytes + sizeof(T));
    out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
  } else {
    out.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
}

void writePly(std::ostream& out, std::span<const TriangleMesh> meshes, bool binary) {
  TriangleMesh all;
  for (const TriangleMesh& mesh : meshes) appendMesh(all, mesh);
  const bool normals = !all.normals.empty();
  const bool uvs = !all.uvs.empty();

  std::string text = "ply\nformat ";
  text += binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  text += "comment written by flypath\n";
  text += "element vertex " + std::to_string(all.positions.size()) + '\n';
  for (const char* p : {"x", "y", "z"}) text += std::string("property double ") + p + '\n';
  if (normals)
    for (const char* p : {"nx", "ny", "nz"}) text += std::string("property double ") + p + '\n';
  if (uvs)
    for (const char* p : {"u", "v"}) text += std::string("property double ") + p + '\n';
  text += "element face " + std::to_string(all.triangles.size()) + '\n';
  text += "property list uchar uint vertex_indices\nend_header\n";

  auto flush = [&] {
    out.write(text.data(), std::streamsize(text.size()));
    text.clear();
  };
  for (std::size_t i = 0; i < all.positions.size(); ++i) {
    double values[8];
    int count = 0;
    for (int c = 0; c < 3; ++c) values[count++] = all.positions[i][c];
    if (normals)
      for (int c = 0; c < 3; ++c) values[count++] = all.normals[i][c];
    if (uvs)
      for (int c = 0; c < 2; ++c) values[count++] = all.uvs[i][c];
    for (int k = 0; k < count; ++k) {
      if (binary) {
        appendBinary(text, values[k]);
      } else {
        if (k > 0) text += ' ';
        appendNumber(text, values[k]);
      }
    }
    if (!binary) text += '\n';
    if (text.size() > (1u << 20)) flush();
  }
  for (const glm::uvec3& t : all.triangles) {
    if (binary) {
      appendBinary(text, std::uint8_t(3));
      for (int k = 0; k < 3; ++k) appendBinary(text, std::uint32_t(t[k]));
    } else {
      text +=
          "3 " + std::to_string(t.x) + ' ' + std::to_string(t.y) + ' ' + std::to_string(t.z) + '\n';
    }
    if (text.size() > (1u << 20)) flush();
  }
  flush();
}

}  // namespace

MeshFileFormat meshFileFormatFor(const std::filesystem::path& file, const SourceLoc& where) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".obj") return MeshFileFormat::kObj;
  if (extension == ".ply") return MeshFileFormat::kPlyBinary;
  throw Error(where.file.empty() ? SourceLoc{file.string(), 0, 0} : where,
              "cannot write '" + file.string() + "': the extension '" + extension +
                  "' names no mesh format; use .obj or .ply");
}

void writeMeshes(const std::filesystem::path& file, std::span<const TriangleMesh> meshes,
                 MeshFileFormat format) {
  checkMeshes(meshes, file);
  AtomicFile output(file.string(), format == MeshFileFormat::kPlyBinary);
  switch (format) {
    case MeshFileFormat::kObj:
      writeObj(output.stream(), meshes);
      break;
    case MeshFileFormat::kPlyBinary:
      writePly(output.stream(), meshes, true);
      break;
    case MeshFileFormat::kPlyAscii:
      writePly(output.stream(), meshes, false);
      break;
  }
  output.commit();
}

}  // namespace flypath::geometry
