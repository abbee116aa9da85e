#pragma once

// Per-vertex tangents for tangent-space normal maps, built as MikkTSpace builds them
// (Mikkelsen 2008, the convention of glTF's normalTexture and of Blender's baker): each
// face's tangent dp/du and bitangent dp/dv from its texture coordinates, projected into the
// tangent plane of the vertex normal, normalized and weighted by the face's angle at that
// corner, summed over the faces that share the vertex, then orthonormalized against the
// normal; the handedness is the sign of the summed bitangent against normal x tangent. (Not
// taken over from MikkTSpace: splitting a vertex whose faces disagree in handedness; glTF
// files already split vertices at texture seams.) The shading side uses MikkTSpace's
// per-pixel rule: bitangent = sign (n x t) from the interpolated, unnormalized n and t.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flypath::render {

// 4 floats per vertex (x, y, z, handedness +1 or -1): unit tangents orthogonal to the vertex
// normals. `positions` and `normals` hold 3 floats per vertex, `uvs` 2, `indices` 3 per
// triangle. A vertex whose faces give no usable tangent (no texture-coordinate area) gets
// one perpendicular to its normal, handedness +1.
std::vector<float> vertexTangents(const float* positions, const float* normals, const float* uvs,
                                  std::size_t vertexCount, const std::uint32_t* indices,
                                  std::size_t triangleCount);

}  // namespace flypath::render
