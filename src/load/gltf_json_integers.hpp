#pragma once
// What the JSON of a glTF file is checked for before tinygltf parses it.
//
// nlohmann::json, under tinygltf, recurses once per nesting level of arrays and objects,
// so a file nested 100 000 deep overflows the stack: the nesting is bounded. glTF itself
// needs a handful of levels; 256 leaves room for deep `extras`.
//
// tinygltf reads a glTF index (a node, a child, an accessor, a byteStride, ...) into an
// int, and a larger JSON integer wraps: `"node": 4294967296` animated node 0. So every
// integer of the JSON text is checked to fit an int first, except the few sizes
// tinygltf reads as 64-bit (count, byteLength, byteOffset: their own checks name the
// element) and anything under `extras`, which is the application's, not glTF's.

#include <cstddef>
#include <string>

namespace quatray::gltf {

/// Empty, or what is wrong, with its line and column: the first place nested too deep,
/// else the first integer too large for an index.
std::string oversized_json(const unsigned char* text, std::size_t size);

}  // namespace quatray::gltf
