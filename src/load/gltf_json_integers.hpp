#pragma once
// tinygltf reads a glTF index (a node, a child, an accessor, a byteStride, ...) into an
// int, and a larger JSON integer wraps: `"node": 4294967296` animated node 0. So every
// integer of the JSON text is checked to fit an int first, except the few sizes
// tinygltf reads as 64-bit (count, byteLength, byteOffset: their own checks name the
// element) and anything under `extras`, which is the application's, not glTF's.

#include <cstddef>
#include <string>

namespace quatray::gltf {

/// Empty, or what is wrong with the first integer too large for an index, with its
/// line and column.
std::string oversized_integer(const unsigned char* text, std::size_t size);

}  // namespace quatray::gltf
