#include "geometry/mesh_writer.hpp"

#include <cctype>
#include <charconv>
#include <cstring>
#include <filesystem>

namespace quatray {

// PLY's binary_little_endian values are copied from memory as they are.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the PLY writer assumes little endian");

namespace {

constexpr std::size_t kBufferBytes = 1 << 20;

/// Collects bytes and hands them to the sink a buffer at a time.
class Stream {
 public:
  explicit Stream(const ByteSink& sink) : sink_(sink) { buffer_.reserve(kBufferBytes + 256); }
  void text(const std::string& s) { append(s.data(), s.size()); }
  void append(const char* data, std::size_t size) {
    buffer_.append(data, size);
    if (buffer_.size() >= kBufferBytes) flush();
  }
  void flush() {
    if (!buffer_.empty()) sink_(buffer_.data(), buffer_.size());
    buffer_.clear();
  }

 private:
  const ByteSink& sink_;
  std::string buffer_;
};

/// One line of header text: a newline in a node or file name must not end it early.
std::string one_line(std::string s) {
  for (char& c : s)
    if (std::iscntrl(static_cast<unsigned char>(c))) c = ' ';
  return s;
}

std::string ply_header(const WorldMesh& mesh, const std::string& comment) {
  return "ply\nformat binary_little_endian 1.0\ncomment " + one_line(comment) +
         "\nelement vertex " + std::to_string(mesh.vertex_count()) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(mesh.triangle_count()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

/// +0 for −0, so the files never say "-0".
float unsigned_zero(float x) {
  return x == 0.0f ? 0.0f : x;
}

void write_ply(const WorldMesh& mesh, const std::string& comment, Stream& out) {
  out.text(ply_header(mesh, comment));
  mesh.for_each_instance([&](const WorldInstance& instance) {
    for (std::size_t v = 0; v < instance.mesh->positions.size(); ++v) {
      const glm::vec3 p = instance.position(v);
      const float xyz[3] = {unsigned_zero(p.x), unsigned_zero(p.y), unsigned_zero(p.z)};
      out.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    }
  });
  std::uint64_t first = 0;  // of the instance's vertices in the file
  mesh.for_each_instance([&](const WorldInstance& instance) {
    for (std::size_t f = 0; f < instance.mesh->triangles.size(); ++f) {
      const glm::uvec3 t = instance.triangle(f);
      char face[13];
      face[0] = 3;
      const std::int32_t index[3] = {static_cast<std::int32_t>(first + t.x),
                                     static_cast<std::int32_t>(first + t.y),
                                     static_cast<std::int32_t>(first + t.z)};
      std::memcpy(face + 1, index, sizeof index);
      out.append(face, sizeof face);
    }
    first += instance.mesh->positions.size();
  });
}

/// Writes " " and x as %.9g would print it (to_chars: no locale, and several times
/// faster than snprintf, which made most of a big OBJ's time); returns the end.
char* put_number(char* at, float x) {
  *at++ = ' ';
  return std::to_chars(at, at + 24, unsigned_zero(x), std::chars_format::general, 9).ptr;
}

char* put_index(char* at, std::uint64_t i) {
  *at++ = ' ';
  return std::to_chars(at, at + 24, i).ptr;
}

void write_obj(const WorldMesh& mesh, const std::string& comment, Stream& out) {
  out.text("# " + one_line(comment) + "\n");
  std::uint64_t first = 1;  // OBJ counts vertices from 1, through the whole file
  char line[128];           // "v" and three numbers of at most 15 characters, or "f" and three
  mesh.for_each_instance([&](const WorldInstance& instance) {
    out.text("o " + one_line(instance.name) + "\n");
    for (std::size_t v = 0; v < instance.mesh->positions.size(); ++v) {
      const glm::vec3 p = instance.position(v);
      char* at = line;
      *at++ = 'v';
      at = put_number(put_number(put_number(at, p.x), p.y), p.z);
      *at++ = '\n';
      out.append(line, static_cast<std::size_t>(at - line));
    }
    for (std::size_t f = 0; f < instance.mesh->triangles.size(); ++f) {
      const glm::uvec3 t = instance.triangle(f);
      char* at = line;
      *at++ = 'f';
      at = put_index(put_index(put_index(at, first + t.x), first + t.y), first + t.z);
      *at++ = '\n';
      out.append(line, static_cast<std::size_t>(at - line));
    }
    first += instance.mesh->positions.size();
  });
}

}  // namespace

std::optional<MeshFormat> mesh_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".obj") return MeshFormat::Obj;
  return std::nullopt;
}

std::uint64_t minimum_file_bytes(const WorldMesh& mesh, MeshFormat format,
                                 const std::string& comment) {
  if (format == MeshFormat::Ply)
    return ply_header(mesh, comment).size() + 12 * mesh.vertex_count() + 13 * mesh.triangle_count();
  // "# comment\n", then "o N\n", "v 0 0 0\n" and "f 1 2 3\n" at the shortest.
  return comment.size() + 3 + 4 * mesh.instance_count() + 8 * mesh.vertex_count() +
         8 * mesh.triangle_count();
}

void write_mesh(const WorldMesh& mesh, MeshFormat format, const std::string& comment,
                const ByteSink& sink) {
  Stream out(sink);
  if (format == MeshFormat::Ply)
    write_ply(mesh, comment, out);
  else
    write_obj(mesh, comment, out);
  out.flush();
}

}  // namespace quatray
