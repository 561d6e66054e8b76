// PLY (ASCII, binary little and big endian) and STL (ASCII, binary) meshes, read by
// quatray itself. assimp 5.2.5 from Debian was the first choice; fuzzing found it
// looping forever on a malformed PLY header, aborting in its triangulation on a PLY
// body with a stray byte, and leaking on a malformed ASCII STL (the inputs are kept in
// fuzz/regressions). Both formats are small enough to read exactly, with every count,
// size and index checked against the file.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <sstream>

#include "geometry/shape_geometry.hpp"

namespace quatray {

namespace {

// ---- PLY -----------------------------------------------------------------------

enum class Format { Ascii, Little, Big };

struct Property {
  std::string name;
  int bytes = 0;      ///< of the value (of each item, for a list)
  bool real = false;  ///< float or double
  bool is_signed = false;
  int count_bytes = 0;  ///< a list: bytes of its length; 0: a scalar
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t body = 0;  ///< byte offset of the data
};

bool type_of(const std::string& t, Property& p) {
  static const struct {
    const char* name;
    int bytes;
    bool real, is_signed;
  } kTypes[] = {
      {"char", 1, false, true},    {"uchar", 1, false, false},  {"short", 2, false, true},
      {"ushort", 2, false, false}, {"int", 4, false, true},     {"uint", 4, false, false},
      {"float", 4, true, true},    {"double", 8, true, true},   {"int8", 1, false, true},
      {"uint8", 1, false, false},  {"int16", 2, false, true},   {"uint16", 2, false, false},
      {"int32", 4, false, true},   {"uint32", 4, false, false}, {"float32", 4, true, true},
      {"float64", 8, true, true}};
  for (const auto& k : kTypes)
    if (t == k.name) return p.bytes = k.bytes, p.real = k.real, p.is_signed = k.is_signed, true;
  return false;
}

Header read_header(const std::string& path, const std::string& data) {
  Header h;
  std::size_t at = 0;
  for (int line = 1;; ++line) {
    const std::size_t end = data.find('\n', at);
    if (end == std::string::npos) bad_mesh(path, "the PLY header has no end_header");
    std::string text = data.substr(at, end - at);
    at = end + 1;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream in(text);
    std::vector<std::string> w{std::istream_iterator<std::string>(in), {}};
    const auto bad = [&](const std::string& why) {
      bad_mesh(path, "line " + std::to_string(line) + " of the PLY header: " + why);
    };
    if (line == 1) {
      if (text != "ply") bad("a PLY file starts with the line \"ply\"");
    } else if (line == 2) {
      if (w.size() != 3 || w[0] != "format" || w[2] != "1.0") bad("expected \"format TYPE 1.0\"");
      if (w[1] == "ascii")
        h.format = Format::Ascii;
      else if (w[1] == "binary_little_endian")
        h.format = Format::Little;
      else if (w[1] == "binary_big_endian")
        h.format = Format::Big;
      else
        bad("unknown format \"" + w[1] + "\"");
    } else if (w.empty() || w[0] == "comment" || w[0] == "obj_info") {
    } else if (w[0] == "element") {
      if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos ||
          w[2].size() > 10)
        bad("expected \"element NAME COUNT\"");
      h.elements.push_back({w[1], std::stoull(w[2]), {}});
    } else if (w[0] == "property") {
      if (h.elements.empty()) bad("a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        Property count;
        if (!type_of(w[2], count) || count.real) bad("a list's length needs an integer type");
        if (!type_of(w[3], p)) bad("unknown property type \"" + w[3] + "\"");
        p.count_bytes = count.bytes;
        p.name = w[4];
      } else if (w.size() == 3) {
        if (!type_of(w[1], p)) bad("unknown property type \"" + w[1] + "\"");
        p.name = w[2];
      } else {
        bad("expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"");
      }
      h.elements.back().properties.push_back(p);
    } else if (w[0] == "end_header" && w.size() == 1) {
      h.body = at;
      return h;
    } else if (h.elements.empty()) {
      // Before the first element, an unknown line is a comment written without the
      // word (Blender 2.4 wrote its credit line so).
    } else {
      bad("unexpected \"" + text.substr(0, 40) + "\"");
    }
  }
}

/// Reads the values of a PLY body, ASCII or binary, one at a time, never past the end.
class PlyReader {
 public:
  PlyReader(const std::string& path, const std::string& data, const Header& h)
      : path_(path), data_(data), at_(h.body), format_(h.format) {}

  double value(const Property& p, int bytes) {
    if (format_ == Format::Ascii) return word();
    if (at_ + std::size_t(bytes) > data_.size()) bad_mesh(path_, "the PLY data ends early");
    unsigned char b[8];
    std::memcpy(b, data_.data() + at_, std::size_t(bytes));
    at_ += std::size_t(bytes);
    if (format_ == Format::Big) std::reverse(b, b + bytes);
    if (p.real && bytes == 4) {
      float f;
      std::memcpy(&f, b, 4);
      return f;
    }
    if (p.real) {
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    uint64_t u = 0;
    for (int i = bytes - 1; i >= 0; --i) u = (u << 8) | b[i];
    if (p.is_signed && (b[bytes - 1] & 0x80))
      return double(int64_t(u | (~uint64_t(0) << (8 * bytes))));
    return double(u);
  }

 private:
  double word() {
    while (at_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[at_]))) ++at_;
    const std::size_t start = at_;
    while (at_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[at_]))) ++at_;
    if (start == at_) bad_mesh(path_, "the PLY data ends early");
    const std::string w = data_.substr(start, at_ - start);
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size())
      bad_mesh(path_, "\"" + w.substr(0, 20) + "\" in the PLY data is not a number");
    return v;
  }

  const std::string& path_;
  const std::string& data_;
  std::size_t at_;
  Format format_;
};

}  // namespace

TriangleMesh load_ply(const std::string& path) {
  const std::string data = read_mesh_file(path);
  const Header h = read_header(path, data);
  PlyReader in(path, data, h);
  TriangleMesh mesh;
  bool normals = false;
  std::size_t vertices = 0;
  for (const Element& e : h.elements) {
    // A count no file of this size could hold is a corrupt header, not a reason to
    // reserve gigabytes (each element is at least one byte, or one ASCII character).
    if (e.count > data.size())
      bad_mesh(path, "element " + e.name + " claims " + std::to_string(e.count) +
                         " items, more than the file could hold");
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int slot[6] = {-1, -1, -1, -1, -1, -1};  // x y z nx ny nz
    int indices = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      static const char* kNames[6] = {"x", "y", "z", "nx", "ny", "nz"};
      for (int s = 0; s < 6; ++s)
        if (e.properties[k].name == kNames[s] && !e.properties[k].count_bytes) slot[s] = int(k);
      if (is_face && e.properties[k].count_bytes &&
          (e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index"))
        indices = int(k);
    }
    if (is_vertex) {
      if (slot[0] < 0 || slot[1] < 0 || slot[2] < 0)
        bad_mesh(path, "the vertex element has no x, y and z");
      normals = slot[3] >= 0 && slot[4] >= 0 && slot[5] >= 0;
      vertices = e.count;
      mesh.positions.reserve(e.count);
    }
    if (is_face && indices < 0) bad_mesh(path, "the face element has no vertex_indices list");
    std::vector<double> row(e.properties.size());
    std::vector<uint32_t> polygon;
    for (std::size_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.count_bytes) {
          row[k] = in.value(p, p.bytes);
          continue;
        }
        Property count_type;
        count_type.is_signed = false;
        const double n = in.value(count_type, p.count_bytes);
        if (!(n >= 0) || n > 1e6)
          bad_mesh(path, "a list of " + std::to_string(n) + " items in element " + e.name);
        polygon.clear();
        for (std::size_t j = 0; j < std::size_t(n); ++j) {
          const double v = in.value(p, p.bytes);
          if (int(k) == indices) {
            if (!(v >= 0) || v >= double(vertices) || v != std::floor(v))
              bad_mesh(path, "face " + std::to_string(i) + " refers to vertex " +
                                 std::to_string(v) + " of " + std::to_string(vertices));
            polygon.push_back(uint32_t(v));
          }
        }
        if (is_face && int(k) == indices)
          for (std::size_t j = 1; j + 1 < polygon.size(); ++j)
            mesh.triangles.emplace_back(polygon[0], polygon[j], polygon[j + 1]);
      }
      if (is_vertex) {
        const glm::vec3 p(row[slot[0]], row[slot[1]], row[slot[2]]);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          bad_mesh(path, "vertex " + std::to_string(i) + " is not finite");
        mesh.positions.push_back(p);
        if (normals) {
          const glm::vec3 n(row[slot[3]], row[slot[4]], row[slot[5]]);
          const float length = glm::length(n);
          if (!(length > 0) || !std::isfinite(length))
            normals = false;
          else
            mesh.normals.push_back(n / length);
        }
      }
    }
  }
  if (!normals) mesh.normals.clear();
  if (mesh.triangles.empty()) bad_mesh(path, "it has no triangles");
  return mesh;
}

// ---- STL -----------------------------------------------------------------------

TriangleMesh load_stl(const std::string& path) {
  const std::string data = read_mesh_file(path);
  TriangleMesh mesh;
  const auto add = [&](const glm::vec3(&v)[3]) {
    for (const auto& p : v)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        bad_mesh(path, "a vertex is not finite");
    const auto base = uint32_t(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), std::begin(v), std::end(v));
    mesh.triangles.emplace_back(base, base + 1, base + 2);
  };
  uint32_t count = 0;
  if (data.size() >= 84) std::memcpy(&count, data.data() + 80, 4);
  if (data.size() >= 84 && data.size() == 84 + 50 * std::size_t(count)) {  // binary
    for (uint32_t t = 0; t < count; ++t) {
      float f[9];
      std::memcpy(f, data.data() + 84 + 50 * std::size_t(t) + 12, sizeof f);  // after the normal
      add({{f[0], f[1], f[2]}, {f[3], f[4], f[5]}, {f[6], f[7], f[8]}});
    }
  } else {
    std::istringstream in(data);
    std::string w;
    if (!(in >> w) || w != "solid")
      bad_mesh(path, "neither binary STL (84 + 50 bytes a triangle) nor ASCII STL (\"solid\")");
    std::getline(in, w);  // the solid's name
    const auto expect = [&](const char* word) {
      if (!(in >> w) || w != word)
        bad_mesh(path, std::string("expected \"") + word + "\" in ASCII STL");
    };
    while (in >> w) {
      if (w == "endsolid") {
        std::getline(in, w);
        if (in >> w && w == "solid") {
          std::getline(in, w);
          continue;
        }  // another solid
        break;
      }
      if (w != "facet")
        bad_mesh(path, "expected \"facet\" in ASCII STL, got \"" + w.substr(0, 20) + "\"");
      expect("normal");
      float ignored;
      for (int i = 0; i < 3; ++i)
        if (!(in >> ignored)) bad_mesh(path, "a facet normal needs three numbers");
      expect("outer");
      expect("loop");
      glm::vec3 v[3];
      for (auto& p : v) {
        expect("vertex");
        if (!(in >> p.x >> p.y >> p.z)) bad_mesh(path, "a vertex needs three numbers");
      }
      expect("endloop");
      expect("endfacet");
      add(v);
    }
  }
  if (mesh.triangles.empty()) bad_mesh(path, "it has no triangles");
  return mesh;  // no normals: STL's per-face ones are the faces' own (and often zero)
}

}  // namespace quatray
