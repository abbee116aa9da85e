#include "geometry/obj_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "geometry/mesh_file_text.h"

namespace flypath::geometry {

namespace {

using mesh_text::isBlank;

constexpr std::uint32_t kNone = ~0u;

// A face corner: indices (0-based, resolved) of its position, texture coordinate and normal.
struct Corner {
  std::uint32_t v = kNone, vt = kNone, vn = kNone;
  bool operator==(const Corner&) const = default;
};

struct CornerHash {
  std::size_t operator()(const Corner& c) const {
    std::uint64_t h = c.v * 0x9E3779B97F4A7C15ull;
    h ^= (c.vt + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
    h ^= (c.vn + 0x85EBCA77C2B2AE63ull) * 0x165667B19E3779F9ull;
    return std::size_t(h ^ (h >> 29));
  }
};

// What the first pass counts in one chunk of lines.
struct ChunkCounts {
  std::size_t lines = 0, v = 0, vt = 0, vn = 0;
};

struct ChunkError {
  std::size_t line = 0, column = 0;  // line within the chunk, 0-based
  std::string message;
};

// What the second pass reads from one chunk: triangles (three corners each), the material of
// each (an index into `materials`, or -1 for the material in force where the chunk begins),
// the names of the MTL files.
struct ChunkFaces {
  std::vector<Corner> corners;
  std::vector<int> material;  // one per triangle; -1: the one in force at the chunk's start
  std::vector<std::string> materials;
  int lastMaterial = -1;  // in force at the chunk's end (-1: as at its start)
  std::vector<std::string> mtllibs;
  std::size_t faces = 0;
  bool hasVt = false, hasVn = false;
  std::optional<ChunkError> error;
};

bool startsWord(const char* p, const char* end, std::string_view word) {
  const std::size_t n = word.size();
  if (std::size_t(end - p) < n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] != word[i]) return false;
  return std::size_t(end - p) == n || isBlank(p[n]) || p[n] == '\n';
}

ChunkCounts countChunk(std::string_view text) {
  ChunkCounts counts;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    while (p < end && isBlank(*p)) ++p;
    if (p + 1 < end && p[0] == 'v') {
      if (isBlank(p[1]))
        ++counts.v;
      else if (p + 2 < end && isBlank(p[2]) && p[1] == 't')
        ++counts.vt;
      else if (p + 2 < end && isBlank(p[2]) && p[1] == 'n')
        ++counts.vn;
    }
    const void* newline = std::memchr(p, '\n', std::size_t(end - p));
    if (newline == nullptr) break;
    p = static_cast<const char*>(newline) + 1;
    ++counts.lines;
  }
  return counts;
}

// The rest of the line from `p`, trimmed.
std::string_view restOfLine(const char* p, const char* end) {
  while (p < end && isBlank(*p)) ++p;
  const char* q = p;
  while (q < end && *q != '\n') ++q;
  while (q > p && isBlank(q[-1])) --q;
  return std::string_view(p, std::size_t(q - p));
}

// The names of an `mtllib` statement (what follows the keyword), separated by blanks (a name
// with blanks cannot be told apart: take the words).
void appendMtllibNames(std::string_view names, std::vector<std::string>& out) {
  std::size_t i = 0;
  while (i < names.size()) {
    while (i < names.size() && isBlank(names[i])) ++i;
    std::size_t j = i;
    while (j < names.size() && !isBlank(names[j])) ++j;
    if (j > i) out.emplace_back(names.substr(i, j - i));
    i = j;
  }
}

std::string shownToken(const char* p, const char* end) {
  const char* q = p;
  while (q < end && !isBlank(*q) && *q != '\n' && q - p < 40) ++q;
  return q == p ? std::string("the end of the line") : "'" + std::string(p, q) + "'";
}

class ChunkParser {
 public:
  ChunkParser(std::string_view text, const ChunkCounts& before, const ChunkCounts& total,
              std::vector<glm::dvec3>& positions, std::vector<glm::dvec2>& uvs,
              std::vector<glm::dvec3>& normals, ChunkFaces& out)
      : text_(text),
        before_(before),
        total_(total),
        positions_(positions),
        uvs_(uvs),
        normals_(normals),
        out_(out) {}

  void run() {
    const char* p = text_.data();
    const char* end = p + text_.size();
    while (p < end && !out_.error) {
      lineStart_ = p;
      const void* newline = std::memchr(p, '\n', std::size_t(end - p));
      const char* lineEnd = newline ? static_cast<const char*>(newline) : end;
      parseLine(p, lineEnd);
      p = lineEnd + 1;
      ++line_;
    }
    out_.lastMaterial = material_;
  }

 private:
  void fail(const char* at, std::string message) {
    if (out_.error) return;
    out_.error = ChunkError{line_, std::size_t(at - lineStart_) + 1, std::move(message)};
  }

  // Reads up to `most` numbers; how many, or -1 after an error.
  int numbers(const char*& p, const char* end, double* values, int least, int most,
              const char* what) {
    int n = 0;
    for (;;) {
      while (p < end && isBlank(*p)) ++p;
      if (p == end || *p == '#') break;
      if (n == most) {
        // Anything beyond (vertex colours after w, say) is allowed if it is numbers.
        double ignored;
        if (!mesh_text::readDouble(p, end, ignored) || (p < end && !isBlank(*p))) {
          fail(p, shownToken(p, end) + " is not a number; " + what);
          return -1;
        }
        continue;
      }
      const char* start = p;
      if (!mesh_text::readDouble(p, end, values[n]) || (p < end && !isBlank(*p) && *p != '#')) {
        p = start;
        fail(start, shownToken(start, end) + " is not a number; " + what);
        return -1;
      }
      ++n;
    }
    if (n < least) {
      fail(p, "only " + std::to_string(n) + (n == 1 ? " number" : " numbers") + "; " + what);
      return -1;
    }
    return n;
  }

  // One index of a corner: 1-based, or negative counting back from the latest element; the
  // 0-based index, or kNone after an error.
  std::uint32_t index(const char*& p, const char* end, std::size_t seen, std::size_t count,
                      const char* element, const char* keyword) {
    const char* start = p;
    long long raw = 0;
    if (!mesh_text::readInteger(p, end, raw)) {
      fail(start, shownToken(start, end) +
                      " is not a face corner; corners are v, v/vt, v//vn or v/vt/vn with whole "
                      "numbers");
      return kNone;
    }
    if (raw == 0) {
      fail(start, std::string("the face refers to ") + element +
                      " 0; OBJ indices start at 1 (negative ones count back from the latest " +
                      keyword + " line)");
      return kNone;
    }
    auto plural = [&] {
      return std::string(element) == "vertex" ? std::string("vertices")
                                              : std::string(element) + "s";
    };
    long long resolved = raw > 0 ? raw - 1 : (long long)seen + raw;
    if (raw > 0 && resolved >= (long long)count) {
      fail(start, std::string("the face refers to ") + element + " " + std::to_string(raw) +
                      "; the file has " + std::to_string(count) + " " +
                      (count == 1 ? std::string(element) : plural()) + " (" + keyword + " lines)");
      return kNone;
    }
    if (raw < 0 && resolved < 0) {
      fail(start, std::string("the face refers to ") + element + " " + std::to_string(raw) +
                      " (counting back from the latest), but " + std::to_string(seen) + " " +
                      (seen == 1 ? std::string(element) + " comes" : plural() + " come") +
                      " before it");
      return kNone;
    }
    return std::uint32_t(resolved);
  }

  void parseFace(const char* p, const char* end) {
    corners_.clear();
    for (;;) {
      while (p < end && isBlank(*p)) ++p;
      if (p == end || *p == '#') break;
      Corner c;
      c.v = index(p, end, before_.v + v_, total_.v, "vertex", "v");
      if (c.v == kNone) return;
      if (p < end && *p == '/') {
        ++p;
        if (p < end && *p != '/') {
          // A file without vt lines: the indices say nothing (as in other readers).
          if (total_.vt == 0) {
            long long ignored;
            if (!mesh_text::readInteger(p, end, ignored)) c.vt = kNone;
          } else {
            c.vt = index(p, end, before_.vt + vt_, total_.vt, "texture coordinate", "vt");
            if (c.vt == kNone) return;
            out_.hasVt = true;
          }
        }
        if (p < end && *p == '/') {
          ++p;
          if (total_.vn == 0) {
            long long ignored;
            if (!mesh_text::readInteger(p, end, ignored)) c.vn = kNone;
          } else {
            c.vn = index(p, end, before_.vn + vn_, total_.vn, "normal", "vn");
            if (c.vn == kNone) return;
            out_.hasVn = true;
          }
        }
      }
      if (p < end && !isBlank(*p) && *p != '#') {
        fail(p, shownToken(p, end) +
                    " is not a face corner; corners are v, v/vt, v//vn or v/vt/vn with whole "
                    "numbers");
        return;
      }
      corners_.push_back(c);
    }
    if (corners_.size() < 3) return;  // a point or a line: not part of a surface
    ++out_.faces;
    for (std::size_t k = 1; k + 1 < corners_.size(); ++k) {
      out_.corners.push_back(corners_[0]);
      out_.corners.push_back(corners_[k]);
      out_.corners.push_back(corners_[k + 1]);
      out_.material.push_back(material_);
    }
  }

  void parseLine(const char* p, const char* end) {
    while (p < end && isBlank(*p)) ++p;
    if (p == end || *p == '#') return;
    double values[4] = {0, 0, 0, 0};
    if (*p != 'v' && *p != 'f' && *p != 'u' && *p != 'm') return;  // o, g, s, l, p, ...
    if (startsWord(p, end, "v")) {
      p += 1;
      if (numbers(p, end, values, 3, 4, "a vertex is 'v x y z' with an optional w (or r g b)") < 0)
        return;
      positions_[before_.v + v_++] = glm::dvec3(values[0], values[1], values[2]);
    } else if (startsWord(p, end, "vt")) {
      p += 2;
      if (numbers(p, end, values, 1, 3, "a texture coordinate is 'vt u [v [w]]'") < 0) return;
      uvs_[before_.vt + vt_++] = glm::dvec2(values[0], values[1]);
    } else if (startsWord(p, end, "vn")) {
      p += 2;
      if (numbers(p, end, values, 3, 3, "a normal is 'vn x y z'") < 0) return;
      normals_[before_.vn + vn_++] = glm::dvec3(values[0], values[1], values[2]);
    } else if (startsWord(p, end, "f")) {
      parseFace(p + 1, end);
    } else if (startsWord(p, end, "usemtl")) {
      const std::string name(restOfLine(p + 6, end));
      auto found = std::find(out_.materials.begin(), out_.materials.end(), name);
      material_ = int(found - out_.materials.begin());
      if (found == out_.materials.end()) out_.materials.push_back(name);
    } else if (startsWord(p, end, "mtllib")) {
      appendMtllibNames(restOfLine(p + 6, end), out_.mtllibs);
    }
  }

  static constexpr int kUnset = -1;
  std::string_view text_;
  const ChunkCounts before_;
  const ChunkCounts total_;
  std::vector<glm::dvec3>& positions_;
  std::vector<glm::dvec2>& uvs_;
  std::vector<glm::dvec3>& normals_;
  ChunkFaces& out_;
  std::vector<Corner> corners_;
  const char* lineStart_ = nullptr;
  std::size_t line_ = 0;
  std::size_t v_ = 0, vt_ = 0, vn_ = 0;
  int material_ = kUnset;
};

struct MtlMaterial {
  ImportedMaterial material;
  std::string texture;  // as written
};

double clampUnit(double v) {
  return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}

// The materials of one MTL file (newmtl, Kd, Ke, map_Kd), or none if it cannot be read.
void readMtl(const std::filesystem::path& file, std::vector<MtlMaterial>& materials) {
  std::ifstream in(file);
  if (!in) return;
  MtlMaterial* current = nullptr;
  for (std::string line; std::getline(in, line);) {
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end && isBlank(*p)) ++p;
    auto three = [&](const char* q, glm::dvec3& out) {
      double v[3];
      for (double& x : v) {
        while (q < end && isBlank(*q)) ++q;
        if (!mesh_text::readDouble(q, end, x)) return;
      }
      out = glm::dvec3(v[0], v[1], v[2]);
    };
    if (startsWord(p, end, "newmtl")) {
      materials.push_back(MtlMaterial{});
      current = &materials.back();
      current->material.name = std::string(restOfLine(p + 6, end));
    } else if (current == nullptr) {
      continue;
    } else if (startsWord(p, end, "Kd")) {
      glm::dvec3 kd = current->material.color;
      three(p + 2, kd);
      current->material.color = glm::dvec3(clampUnit(kd.x), clampUnit(kd.y), clampUnit(kd.z));
    } else if (startsWord(p, end, "Ke")) {
      glm::dvec3 ke(0.0);
      three(p + 2, ke);
      current->material.emission = glm::max(ke, glm::dvec3(0.0));
      if (!std::isfinite(ke.x + ke.y + ke.z)) current->material.emission = glm::dvec3(0.0);
    } else if (startsWord(p, end, "map_Kd")) {
      // Options (-s, -o, -bm ...) come first; the file is the last word.
      const std::string_view rest = restOfLine(p + 6, end);
      const std::size_t blank = rest.find_last_of(" \t");
      current->texture =
          std::string(blank == std::string_view::npos ? rest : rest.substr(blank + 1));
    }
  }
}

// The names of the file's mtllib statements, as the reader finds them: at the start of a
// line, after blanks. Read in blocks of whole lines (a mesh file of many megabytes is never
// held whole for this), each searched for the word with memmem, not line by line.
std::vector<std::string> mtllibStatements(std::FILE* in) {
  std::vector<std::string> mtllibs;
  constexpr std::string_view kWord = "mtllib";
  std::vector<char> block(1 << 20);
  std::size_t carried = 0;  // the unfinished last line of the block before
  for (;;) {
    if (carried == block.size()) block.resize(2 * block.size());  // a line of a megabyte
    const std::size_t got = std::fread(block.data() + carried, 1, block.size() - carried, in);
    const std::size_t size = carried + got;
    const bool last = got == 0;
    const char* const begin = block.data();
    const void* lastNewline = nullptr;
    for (std::size_t k = size; k > 0 && !last; --k)
      if (begin[k - 1] == '\n') {
        lastNewline = begin + k - 1;
        break;
      }
    // Whole lines only, unless the file ends here.
    const char* const end = last          ? begin + size
                            : lastNewline ? static_cast<const char*>(lastNewline) + 1
                                          : begin;
    for (const char* p = begin; p < end;) {
      const void* hit = memmem(p, std::size_t(end - p), kWord.data(), kWord.size());
      if (hit == nullptr) break;
      const char* word = static_cast<const char*>(hit);
      const char* lineStart = word;
      while (lineStart > begin && isBlank(lineStart[-1])) --lineStart;
      const char* lineEnd =
          static_cast<const char*>(std::memchr(word, '\n', std::size_t(end - word)));
      if (lineEnd == nullptr) lineEnd = end;
      if ((lineStart == begin || lineStart[-1] == '\n') && startsWord(word, lineEnd, kWord))
        appendMtllibNames(restOfLine(word + kWord.size(), lineEnd), mtllibs);
      p = word + kWord.size();
    }
    if (last) break;
    carried = std::size_t(begin + size - end);
    std::memmove(block.data(), end, carried);
  }
  return mtllibs;
}

}  // namespace

std::vector<ReferencedFile> objReferencedFiles(const std::filesystem::path& file) {
  std::vector<ReferencedFile> files;
  std::FILE* in = std::fopen(file.c_str(), "rb");
  if (in == nullptr) return files;
  const std::vector<std::string> mtllibs = mtllibStatements(in);
  std::fclose(in);
  const auto add = [&](const char* kind, const std::filesystem::path& path) {
    addReferencedFile(files, kind, path);
  };
  std::vector<MtlMaterial> materials;
  for (const std::string& lib : mtllibs) {
    const std::filesystem::path path = resolveMeshPath(file, lib);
    add("material library", path);
    readMtl(path, materials);
  }
  // The textures resolve against the mesh file, as readObjFile resolves them.
  for (const MtlMaterial& material : materials)
    if (!material.texture.empty()) add("texture", resolveMeshPath(file, material.texture));
  return files;
}

ImportedModel readObjFile(const std::filesystem::path& file, const SourceLoc& loc, bool byMaterial,
                          bool yUpToZUp) {
  std::string bytes = mesh_text::readWholeFile(file, loc);
  const std::string_view text(bytes);
  const auto chunks = mesh_text::lineChunks(text, mesh_text::chunkCountFor(text.size()));
  const std::size_t n = chunks.size();

  // Pass 1: how many lines and elements each chunk holds, so that pass 2 writes every
  // element straight to its place and resolves relative indices.
  std::vector<ChunkCounts> counts(n);
  mesh_text::parallelFor(n, [&](std::size_t i) {
    counts[i] = countChunk(text.substr(chunks[i].first, chunks[i].second - chunks[i].first));
  });
  std::vector<ChunkCounts> before(n);
  ChunkCounts total;
  for (std::size_t i = 0; i < n; ++i) {
    before[i] = total;
    total.lines += counts[i].lines;
    total.v += counts[i].v;
    total.vt += counts[i].vt;
    total.vn += counts[i].vn;
  }

  // Pass 2: the elements and faces.
  std::vector<glm::dvec3> positions(total.v);
  std::vector<glm::dvec2> uvs(total.vt);
  std::vector<glm::dvec3> normals(total.vn);
  std::vector<ChunkFaces> faces(n);
  mesh_text::parallelFor(n, [&](std::size_t i) {
    ChunkParser(text.substr(chunks[i].first, chunks[i].second - chunks[i].first), before[i], total,
                positions, uvs, normals, faces[i])
        .run();
  });
  for (std::size_t i = 0; i < n; ++i)
    if (faces[i].error)
      mesh_text::throwAt(loc, file, before[i].lines + faces[i].error->line + 1,
                         faces[i].error->column, faces[i].error->message);
  // Everything is parsed: the file's bytes are no longer needed (a big mesh holds them
  // twice over otherwise while its parts are made).
  std::string().swap(bytes);

  // Materials: global indices by first use; a chunk's leading faces take the material in
  // force at its start.
  std::vector<std::string> names;
  std::vector<std::vector<int>> globalOf(n);
  std::vector<std::string> mtllibs;
  int inForce = -1;
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::string& name : faces[i].materials) {
      auto found = std::find(names.begin(), names.end(), name);
      globalOf[i].push_back(int(found - names.begin()));
      if (found == names.end()) names.push_back(name);
    }
    for (int& m : faces[i].material) m = m < 0 ? inForce : globalOf[i][std::size_t(m)];
    if (faces[i].lastMaterial >= 0) inForce = globalOf[i][std::size_t(faces[i].lastMaterial)];
    for (const std::string& lib : faces[i].mtllibs) mtllibs.push_back(lib);
  }
  std::vector<MtlMaterial> mtl;
  if (byMaterial)
    for (const std::string& lib : mtllibs) readMtl(resolveMeshPath(file, lib), mtl);

  // The scene's material of each name (-1: none, or no MTL defines it).
  ImportedModel model;
  std::vector<int> modelMaterial(names.size(), -1);
  if (byMaterial)
    for (std::size_t m = 0; m < names.size(); ++m) {
      auto found = std::find_if(mtl.begin(), mtl.end(), [&](const MtlMaterial& candidate) {
        return candidate.material.name == names[m];
      });
      if (found == mtl.end()) continue;
      ImportedMaterial material = found->material;
      if (!found->texture.empty()) {
        const std::filesystem::path path = resolveMeshPath(file, found->texture);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec))
          throw Error(loc, "the mesh file '" + file.string() + "': material '" + material.name +
                               "' names the texture '" + found->texture +
                               "', which does not exist (looked for " + path.string() +
                               "; texture paths are relative to the mesh file)");
        material.colorTexture = path.string();
      }
      modelMaterial[m] = int(model.materials.size());
      model.materials.push_back(std::move(material));
    }

  // Parts: one per model material in the order of first use (faces without one first).
  std::size_t trianglesRead = 0;
  bool hasVt = false, hasVn = false;
  for (const ChunkFaces& f : faces) {
    trianglesRead += f.corners.size() / 3;
    hasVt = hasVt || f.hasVt;
    hasVn = hasVn || f.hasVn;
  }
  auto partOf = [&](std::size_t chunk, std::size_t triangle) {
    if (!byMaterial) return -1;
    const int m = faces[chunk].material[triangle];
    return m < 0 ? -1 : modelMaterial[std::size_t(m)];
  };
  std::vector<int> partMaterials;
  {
    std::vector<bool> seen(model.materials.size() + 1, false);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t t = 0; t < faces[i].corners.size() / 3; ++t) {
        const int m = partOf(i, t);
        if (!seen[std::size_t(m + 1)]) {
          seen[std::size_t(m + 1)] = true;
          partMaterials.push_back(m);
        }
        if (!byMaterial) break;
      }
  }

  const bool onePart = partMaterials.size() <= 1;
  std::vector<std::uint32_t> positionOf, positionPart;  // several parts without vt, vn
  for (const int material : partMaterials) {
    MeshPart part;
    part.material = material;
    TriangleMesh& mesh = part.mesh;
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t t = 0; t < faces[i].corners.size() / 3; ++t)
        triangles += onePart || partOf(i, t) == material;
    mesh.triangles.reserve(triangles);
    if (!hasVt && !hasVn && onePart) {
      // Corners are positions: the file's vertex list as it is (unused ones are removed).
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<Corner>& c = faces[i].corners;
        for (std::size_t k = 0; k < c.size(); k += 3)
          mesh.triangles.emplace_back(c[k].v, c[k + 1].v, c[k + 2].v);
        std::vector<Corner>().swap(faces[i].corners);
      }
      mesh.positions = std::move(positions);
    } else if (!hasVt && !hasVn) {
      // Corners are positions, several parts: a part's vertices are the positions its
      // triangles use, in the order of first use (a table indexed by position, not a hash).
      if (positionOf.empty()) positionOf.assign(total.v, kNone);
      if (positionPart.empty()) positionPart.assign(total.v, kNone);
      const std::uint32_t stamp = std::uint32_t(model.parts.size());
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<Corner>& c = faces[i].corners;
        for (std::size_t t = 0; t < c.size() / 3; ++t) {
          if (partOf(i, t) != material) continue;
          glm::uvec3 triangle;
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = c[3 * t + std::size_t(k)].v;
            if (positionPart[v] != stamp) {
              positionPart[v] = stamp;
              positionOf[v] = std::uint32_t(mesh.positions.size());
              mesh.positions.push_back(positions[v]);
            }
            triangle[k] = positionOf[v];
          }
          mesh.triangles.push_back(triangle);
        }
      }
    } else {
      // A vertex per distinct (v, vt, vn) corner, in the order of first use.
      std::unordered_map<Corner, std::uint32_t, CornerHash> vertexOf;
      vertexOf.reserve(std::min(total.v * 2, triangles * 3));
      for (std::size_t i = 0; i < n; ++i) {
        const std::vector<Corner>& c = faces[i].corners;
        for (std::size_t t = 0; t < c.size() / 3; ++t) {
          if (!onePart && partOf(i, t) != material) continue;
          glm::uvec3 triangle;
          for (int k = 0; k < 3; ++k) {
            const Corner& corner = c[3 * t + std::size_t(k)];
            auto [it, added] = vertexOf.try_emplace(corner, std::uint32_t(mesh.positions.size()));
            if (added) {
              mesh.positions.push_back(positions[corner.v]);
              if (hasVt) mesh.uvs.push_back(corner.vt == kNone ? glm::dvec2(0.0) : uvs[corner.vt]);
              if (hasVn)
                // A corner without a normal gets 0, which removeDegenerateTriangles repairs.
                mesh.normals.push_back(corner.vn == kNone ? glm::dvec3(0.0) : normals[corner.vn]);
            }
            triangle[k] = it->second;
          }
          mesh.triangles.push_back(triangle);
        }
      }
    }
    if (yUpToZUp) {
      for (glm::dvec3& q : mesh.positions) q = glm::dvec3(q.x, -q.z, q.y);
      for (glm::dvec3& q : mesh.normals) q = glm::dvec3(q.x, -q.z, q.y);
    }
    model.parts.push_back(std::move(part));
  }
  // The parts hold the mesh now: what was parsed goes before the normals are computed.
  std::vector<ChunkFaces>().swap(faces);
  std::vector<glm::dvec3>().swap(positions);
  std::vector<glm::dvec2>().swap(uvs);
  std::vector<glm::dvec3>().swap(normals);
  mesh_text::finishModel(model, file, loc, trianglesRead);
  return model;
}

}  // namespace flypath::geometry
