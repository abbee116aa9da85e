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

// RFC 4648 base64 decoding (whitespace skipped); throws std::runtime_error on a bad character.
inline std::vector<std::uint8_t> base64Decode(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=' || c == '\n' || c == '\r' || c == ' ')
      continue;
    else
      throw std::runtime_error(std::string("not base64: '") + c + "'");
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    if (++count == 4) {
      out.push_back(static_cast<std::uint8_t>(bits >> 16));
      out.push_back(static_cast<std::uint8_t>(bits >> 8));
      out.push_back(static_cast<std::uint8_t>(bits));
      bits = 0;
      count = 0;
    }
  }
  if (count == 2) out.push_back(static_cast<std::uint8_t>(bits >> 4));
  if (count == 3) {
    out.push_back(static_cast<std::uint8_t>(bits >> 10));
    out.push_back(static_cast<std::uint8_t>(bits >> 2));
  }
  return out;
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
