#include "geometry/ply_reader.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "geometry/mesh_file_text.h"
#include "geometry/ply_header.h"
#include "geometry/worker_threads.h"

namespace flypath::geometry {

namespace {

using mesh_text::isBlank;

// Rows per parallel range of a binary body.
constexpr std::size_t kRowGrain = 1 << 14;

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

Type typeOf(const std::string& word) {
  if (word == "char" || word == "int8") return Type::Int8;
  if (word == "uchar" || word == "uint8") return Type::UInt8;
  if (word == "short" || word == "int16") return Type::Int16;
  if (word == "ushort" || word == "uint16") return Type::UInt16;
  if (word == "int" || word == "int32") return Type::Int32;
  if (word == "uint" || word == "uint32") return Type::UInt32;
  if (word == "float" || word == "float32") return Type::Float32;
  return Type::Float64;  // plyHeaderProblem admits no other word
}

std::size_t sizeOf(Type type) {
  switch (type) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 8;
}

bool isInteger(Type type) {
  return type != Type::Float32 && type != Type::Float64;
}

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool list = false;
  Type countType = Type::UInt8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
  std::size_t headerLine = 0;
  int find(std::string_view name) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == name) return int(i);
    return -1;
  }
};

enum class Format { Ascii, LittleEndian, BigEndian };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;  // the first byte after end_header's line
  std::size_t lines = 0;       // header lines
};

Header parseHeader(std::string_view text) {
  Header header;
  std::size_t at = 0;
  for (;;) {
    const std::size_t newline = text.find('\n', at);
    std::string line(text.substr(at, newline - at));
    at = newline + 1;
    ++header.lines;
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string word; in >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (w[0] == "format")
      header.format = w[1] == "ascii"                  ? Format::Ascii
                      : w[1] == "binary_little_endian" ? Format::LittleEndian
                                                       : Format::BigEndian;
    else if (w[0] == "element")
      header.elements.push_back(Element{w[1], std::size_t(std::stoull(w[2])), {}, header.lines});
    else if (w[0] == "property" && w[1] == "list")
      header.elements.back().properties.push_back(Property{w[4], typeOf(w[3]), true, typeOf(w[2])});
    else if (w[0] == "property")
      header.elements.back().properties.push_back(Property{w[2], typeOf(w[1]), false, Type::UInt8});
    else if (w[0] == "end_header")
      break;
  }
  header.bodyOffset = at;
  return header;
}

// The roles of the vertex element's properties.
struct VertexLayout {
  int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1, u = -1, v = -1;
};

VertexLayout vertexLayout(const Element& vertex) {
  VertexLayout l;
  l.x = vertex.find("x");
  l.y = vertex.find("y");
  l.z = vertex.find("z");
  l.nx = vertex.find("nx");
  l.ny = vertex.find("ny");
  l.nz = vertex.find("nz");
  for (auto [u, v] :
       {std::pair{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}})
    if (vertex.find(u) >= 0 && vertex.find(v) >= 0) {
      l.u = vertex.find(u);
      l.v = vertex.find(v);
      break;
    }
  if (l.nx < 0 || l.ny < 0 || l.nz < 0) l.nx = l.ny = l.nz = -1;
  return l;
}

// Reads one binary value of `type`, byte-swapped for big-endian files.
double binaryValue(const char* p, Type type, bool swap) {
  unsigned char b[8];
  const std::size_t n = sizeOf(type);
  std::memcpy(b, p, n);
  if (swap) std::reverse(b, b + n);
  switch (type) {
    case Type::Int8:
      return double(std::int8_t(b[0]));
    case Type::UInt8:
      return double(b[0]);
    case Type::Int16: {
      std::int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case Type::UInt16: {
      std::uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case Type::Int32: {
      std::int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Type::UInt32: {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Type::Float32: {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Type::Float64: {
      double v;
      std::memcpy(&v, b, 8);
      return v;
    }
  }
  return 0.0;
}

// A number read from the file as the message shows it: whole numbers without a point, any
// other value (1e29, NaN, 2.5) as %g would, never through a conversion that could overflow.
std::string numberText(double value) {
  char text[32];
  if (std::abs(value) < 1e15 && value == std::floor(value))
    std::snprintf(text, sizeof text, "%.0f", value);
  else
    std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string rowName(const Element& element, std::size_t row) {
  return "the " + element.name + " element's row " + std::to_string(row + 1) + " of " +
         std::to_string(element.count);
}

// A body reader over either encoding: values one at a time, with the place of the last one
// for errors.
class BodyReader {
 public:
  BodyReader(std::string_view text, const Header& header, std::size_t firstLine)
      : text_(text), header_(header), p_(text.data() + header.bodyOffset), line_(firstLine) {
    swap_ = header.format == Format::BigEndian
                ? std::endian::native == std::endian::little
                : header.format == Format::LittleEndian && std::endian::native == std::endian::big;
    lineStart_ = p_;
  }

  bool ascii() const { return header_.format == Format::Ascii; }
  // Binary: the next byte, how many are left, moving on, byte order.
  const char* position() const { return p_; }
  std::size_t remaining() const { return std::size_t(text_.data() + text_.size() - p_); }
  void advance(std::size_t bytes) { p_ += bytes; }
  bool swapped() const { return swap_; }

  // Text: moves to the start of the next non-empty line; false at the end.
  bool nextLine() {
    if (!ascii()) return true;
    const char* end = text_.data() + text_.size();
    if (started_) {
      while (p_ < end && *p_ != '\n') ++p_;
      if (p_ < end) ++p_;
      ++line_;
    }
    started_ = true;
    for (;;) {
      const char* q = p_;
      while (q < end && isBlank(*q)) ++q;
      if (q < end && *q == '\n') {
        p_ = q + 1;
        ++line_;
        continue;
      }
      lineStart_ = p_;
      p_ = q;
      return q < end;
    }
  }

  // The next value of `type`: property `property` of `element`'s row `row` (for errors).
  double value(Type type, const Element& element, std::size_t row, const Property& property) {
    auto what = [&] { return rowName(element, row) + ", " + property.name; };
    const char* end = text_.data() + text_.size();
    if (!ascii()) {
      const std::size_t n = sizeOf(type);
      if (std::size_t(end - p_) < n)
        fail(what() + ": the file ends here; the header promises more data");
      const double v = binaryValue(p_, type, swap_);
      p_ += n;
      return v;
    }
    while (p_ < end && isBlank(*p_)) ++p_;
    if (p_ == end || *p_ == '\n')
      fail(what() + ": the line ends early; the header promises more values");
    const char* start = p_;
    double v = 0.0;
    bool ok;
    if (isInteger(type)) {
      long long i = 0;
      ok = mesh_text::readInteger(p_, end, i);
      v = double(i);
    } else {
      ok = mesh_text::readDouble(p_, end, v);
    }
    if (!ok || (p_ < end && !isBlank(*p_) && *p_ != '\n')) {
      p_ = start;
      const char* q = start;
      while (q < end && !isBlank(*q) && *q != '\n' && q - start < 40) ++q;
      fail(what() + ": '" + std::string(start, q) + "' is not " +
           (isInteger(type) ? "a whole number" : "a number"));
    }
    return v;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw Problem{ascii() ? line_ : 0,
                  ascii() ? std::size_t(p_ - lineStart_) + 1 : std::size_t(p_ - text_.data()),
                  message};
  }

  struct Problem {
    std::size_t line = 0;  // 0 for binary files: `column` is then the byte offset
    std::size_t column = 0;
    std::string message;
  };

 private:
  std::string_view text_;
  const Header& header_;
  const char* p_;
  const char* lineStart_;
  std::size_t line_;
  bool swap_ = false;
  bool started_ = false;
};

}  // namespace

ImportedModel readPlyFile(const std::filesystem::path& file, const SourceLoc& loc, bool yUpToZUp) {
  const std::string bytes = mesh_text::readWholeFile(file, loc);
  const std::string quoted = "'" + file.string() + "'";
  {
    std::istringstream in(bytes.substr(0, std::min<std::size_t>(bytes.size(), 1 << 20)));
    if (auto problem = plyHeaderProblem(in))
      throw Error(loc, "cannot load the mesh file " + quoted + ": " + *problem);
  }
  const std::string_view text(bytes);
  const Header header = parseHeader(text);

  ImportedModel model;
  model.parts.emplace_back();
  TriangleMesh& mesh = model.parts.back().mesh;
  std::size_t trianglesRead = 0;
  bool sawVertices = false;
  BodyReader body(text, header, header.lines + 1);
  try {
    for (const Element& element : header.elements) {
      const bool isVertex = element.name == "vertex" && !sawVertices;
      const bool isFace = element.name == "face";
      VertexLayout layout;
      int indices = -1;
      if (isVertex) {
        sawVertices = true;
        layout = vertexLayout(element);
        if (layout.x < 0 || layout.y < 0 || layout.z < 0)
          mesh_text::throwAt(loc, file, element.headerLine, 0,
                             "the vertex element has no x, y and z properties; a PLY mesh needs "
                             "them");
        mesh.positions.resize(element.count);
        if (layout.nx >= 0) mesh.normals.resize(element.count);
        if (layout.u >= 0) mesh.uvs.resize(element.count);
      }
      if (isFace) {
        indices = element.find("vertex_indices");
        if (indices < 0) indices = element.find("vertex_index");
        if (indices < 0 || !element.properties[std::size_t(indices)].list)
          mesh_text::throwAt(loc, file, element.headerLine, 0,
                             "the face element has no list property vertex_indices (or "
                             "vertex_index); a PLY mesh needs one");
        mesh.triangles.reserve(element.count);
      }
      std::vector<double> values(element.properties.size());
      std::vector<std::uint32_t> polygon;
      std::size_t rowBytes = 0;
      std::vector<std::size_t> offsets;
      for (const Property& property : element.properties) {
        offsets.push_back(rowBytes);
        rowBytes = property.list || rowBytes == std::size_t(-1) ? std::size_t(-1)
                                                                : rowBytes + sizeOf(property.type);
      }
      // Binary rows of fixed size, all there: read straight from their offsets, in parallel.
      std::size_t row = 0;
      if (!body.ascii() && rowBytes != std::size_t(-1) &&
          body.remaining() / std::max<std::size_t>(rowBytes, 1) >= element.count) {
        const bool swap = body.swapped();
        const char* const first = body.position();
        if (isVertex)
          parallelRanges(element.count, kRowGrain, [&](std::size_t begin, std::size_t end) {
            for (std::size_t r = begin; r < end; ++r) {
              const char* base = first + r * rowBytes;
              auto at = [&](int k) {
                return binaryValue(base + offsets[std::size_t(k)],
                                   element.properties[std::size_t(k)].type, swap);
              };
              mesh.positions[r] = glm::dvec3(at(layout.x), at(layout.y), at(layout.z));
              if (layout.nx >= 0)
                mesh.normals[r] = glm::dvec3(at(layout.nx), at(layout.ny), at(layout.nz));
              if (layout.u >= 0) mesh.uvs[r] = glm::dvec2(at(layout.u), at(layout.v));
            }
          });
        body.advance(element.count * rowBytes);
        row = element.count;
      }
      // Binary faces that are all triangles of one index list (what flypath and most writers
      // write): rows of one size, so read in parallel. Anything else (a polygon, an index out
      // of range, a short file) goes the row-by-row way below, which says where.
      if (!body.ascii() && isFace && element.properties.size() == 1 &&
          isInteger(element.properties[0].type) && element.count > 0) {
        const Property& list = element.properties[0];
        const std::size_t countBytes = sizeOf(list.countType), itemBytes = sizeOf(list.type);
        const std::size_t triangleBytes = countBytes + 3 * itemBytes;
        if (body.remaining() / triangleBytes >= element.count) {
          const bool swap = body.swapped();
          const char* const first = body.position();
          const double vertices = double(mesh.positions.size());
          std::vector<glm::uvec3> triangles(element.count);
          std::atomic<bool> uniform{true};
          parallelRanges(element.count, kRowGrain, [&](std::size_t begin, std::size_t end) {
            for (std::size_t r = begin; r < end && uniform.load(std::memory_order_relaxed); ++r) {
              const char* base = first + r * triangleBytes;
              if (binaryValue(base, list.countType, swap) != 3.0) {
                uniform = false;
                return;
              }
              for (int i = 0; i < 3; ++i) {
                const double index =
                    binaryValue(base + countBytes + std::size_t(i) * itemBytes, list.type, swap);
                if (!(index >= 0 && index < vertices)) {
                  uniform = false;
                  return;
                }
                triangles[r][i] = std::uint32_t(index);
              }
            }
          });
          if (uniform.load()) {
            if (mesh.triangles.empty())
              mesh.triangles = std::move(triangles);
            else
              mesh.triangles.insert(mesh.triangles.end(), triangles.begin(), triangles.end());
            trianglesRead += element.count;
            body.advance(element.count * triangleBytes);
            row = element.count;
          }
        }
      }
      // Binary faces of one index list, as flypath and most writers write them.
      if (!body.ascii() && isFace && element.properties.size() == 1 &&
          isInteger(element.properties[0].type)) {
        const Property& list = element.properties[0];
        const std::size_t countBytes = sizeOf(list.countType), itemBytes = sizeOf(list.type);
        const bool swap = body.swapped();
        const double vertices = double(mesh.positions.size());
        for (; row < element.count; ++row) {
          if (body.remaining() < countBytes) break;  // the general path says where
          const double count = binaryValue(body.position(), list.countType, swap);
          if (!(count >= 0 && count <= 1e6) ||
              body.remaining() < countBytes + std::size_t(count) * itemBytes)
            break;
          const char* items = body.position() + countBytes;
          polygon.clear();
          bool valid = true;
          for (std::size_t i = 0; i < std::size_t(count); ++i) {
            const double index = binaryValue(items + i * itemBytes, list.type, swap);
            valid = valid && index >= 0 && index < vertices;
            polygon.push_back(std::uint32_t(std::max(0.0, std::min(index, 4.0e9))));
          }
          if (!valid) break;
          body.advance(countBytes + std::size_t(count) * itemBytes);
          for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
            mesh.triangles.emplace_back(polygon[0], polygon[i], polygon[i + 1]);
            ++trianglesRead;
          }
        }
      }
      for (; row < element.count; ++row) {
        if (!body.nextLine())
          body.fail(rowName(element, row) + ": the file ends here; the header promises " +
                    std::to_string(element.count) + " rows");
        for (std::size_t k = 0; k < element.properties.size(); ++k) {
          const Property& property = element.properties[k];
          if (!property.list) {
            values[k] = body.value(property.type, element, row, property);
            continue;
          }
          const double count = body.value(property.countType, element, row, property);
          // Compared before any conversion: a count of 1e29 or NaN must not become a long.
          if (!(count >= 0 && count <= 1e6) || count != std::floor(count))
            body.fail(rowName(element, row) + ": a list of " + numberText(count) +
                      " items; a list holds a whole number of 0 to 1000000");
          const bool keep = int(k) == indices;
          if (keep) polygon.clear();
          for (long i = 0; i < long(count); ++i) {
            const double index = body.value(property.type, element, row, property);
            if (!keep) continue;
            if (!(index >= 0 && index < double(mesh.positions.size())) ||
                index != std::floor(index))
              body.fail(rowName(element, row) + " refers to vertex " + numberText(index) +
                        "; the file has " + std::to_string(mesh.positions.size()) +
                        " vertices (0-based)");
            polygon.push_back(std::uint32_t(index));
          }
          if (keep && polygon.size() >= 3)
            for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
              mesh.triangles.emplace_back(polygon[0], polygon[i], polygon[i + 1]);
              ++trianglesRead;
            }
        }
        if (isVertex) {
          mesh.positions[row] =
              glm::dvec3(values[std::size_t(layout.x)], values[std::size_t(layout.y)],
                         values[std::size_t(layout.z)]);
          if (layout.nx >= 0)
            mesh.normals[row] =
                glm::dvec3(values[std::size_t(layout.nx)], values[std::size_t(layout.ny)],
                           values[std::size_t(layout.nz)]);
          if (layout.u >= 0)
            mesh.uvs[row] =
                glm::dvec2(values[std::size_t(layout.u)], values[std::size_t(layout.v)]);
        }
      }
    }
  } catch (const BodyReader::Problem& problem) {
    if (problem.line > 0)
      mesh_text::throwAt(loc, file, problem.line, problem.column, problem.message);
    throw Error(loc, "cannot load the mesh file " + quoted + ": byte " +
                         std::to_string(problem.column) + ": " + problem.message);
  }
  if (yUpToZUp) {
    for (glm::dvec3& q : mesh.positions) q = glm::dvec3(q.x, -q.z, q.y);
    for (glm::dvec3& q : mesh.normals) q = glm::dvec3(q.x, -q.z, q.y);
  }
  model.parts.back().material = -1;
  mesh_text::finishModel(model, file, loc, trianglesRead);
  return model;
}

}  // namespace flypath::geometry
