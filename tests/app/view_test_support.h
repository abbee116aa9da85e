#pragma once

// Reading a path view (`flypath plot ... -o view.html`) back as a test sees it, independently
// of the writer: the page's data (#flypath-data) as JSON, the scene's meshes decoded from
// base64 and dequantized, and the spans of the inlined three.js.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "geometry/triangle_mesh.h"
#include "support/base64.h"

namespace flypath::testing {

// The text of the <script ... id="ID"> element (between its tags); nullopt if there is none.
inline std::optional<std::string> scriptText(const std::string& html, const std::string& id) {
  const std::size_t tag = html.find("id=\"" + id + "\"");
  if (tag == std::string::npos) return std::nullopt;
  const std::size_t start = html.find('>', tag);
  const std::size_t end = html.find("</script>", start);
  if (start == std::string::npos || end == std::string::npos) return std::nullopt;
  return html.substr(start + 1, end - start - 1);
}

inline nlohmann::json viewData(const std::string& html) {
  const std::optional<std::string> text = scriptText(html, "flypath-data");
  if (!text) return nlohmann::json();
  return nlohmann::json::parse(*text);
}

template <typename T>
T readLittleEndian(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < sizeof(T); ++k) v |= std::uint64_t(bytes.at(at + k)) << (8 * k);
  return static_cast<T>(v);
}

// The scene's objects as the page draws them: positions lo + extent * q / 65535.
inline std::vector<geometry::TriangleMesh> viewMeshes(const std::string& html,
                                                      const nlohmann::json& data) {
  std::vector<geometry::TriangleMesh> meshes;
  if (data["scene"].is_null()) return meshes;
  const std::vector<std::uint8_t> bytes = base64Decode(*scriptText(html, "flypath-meshes"));
  for (const nlohmann::json& object : data["scene"]["objects"]) {
    geometry::TriangleMesh mesh;
    mesh.name = object["name"];
    const std::size_t vertices = object["vertices"], triangles = object["triangles"];
    const std::size_t positions = object["positions"]["offset"];
    for (std::size_t i = 0; i < vertices; ++i) {
      glm::dvec3 p;
      for (int k = 0; k < 3; ++k)
        p[k] = double(object["lo"][k]) +
               double(object["extent"][k]) *
                   readLittleEndian<std::uint16_t>(bytes, positions + 2 * (3 * i + k)) / 65535.0;
      mesh.positions.push_back(p);
    }
    const std::size_t indices = object["indices"]["offset"];
    const int bitsPerIndex = object["indices"]["bits"];
    for (std::size_t i = 0; i < triangles; ++i) {
      glm::uvec3 t;
      for (int k = 0; k < 3; ++k)
        t[k] = bitsPerIndex == 16
                   ? readLittleEndian<std::uint16_t>(bytes, indices + 2 * (3 * i + k))
                   : readLittleEndian<std::uint32_t>(bytes, indices + 4 * (3 * i + k));
      mesh.triangles.push_back(t);
    }
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

}  // namespace flypath::testing
