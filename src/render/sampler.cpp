// Correlated multi-jittered sampling: A. Kensler, "Correlated Multi-Jittered
// Sampling", Pixar Technical Memo 13-01, 2013.
#include "render/sampler.hpp"

#include <cmath>

namespace quatray {

namespace {

/// A pseudo-random permutation of [0, l) chosen by p (Kensler's listing 3).
uint32_t permute(uint32_t i, uint32_t l, uint32_t p) {
  uint32_t w = l - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
  } while (i >= l);
  return (i + p) % l;
}

/// A hashed number in [0, 1) (Kensler's listing 4).
double hashed_unit(uint32_t i, uint32_t p) {
  i ^= p;
  i ^= i >> 17;
  i ^= i >> 10;
  i *= 0xb36534e5u;
  i ^= i >> 12;
  i ^= i >> 21;
  i *= 0x93fc4795u;
  i ^= 0xdf6e307fu;
  i ^= i >> 17;
  i *= 1u | p >> 18;
  return i * (1.0 / 4294967296.0);
}

uint32_t pixel_pattern(int x, int y, uint32_t frame) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
               frame * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return h;
}

}  // namespace

glm::dvec2 sample_offset(int x, int y, int index, int count) {
  if (count <= 1) return {0.5, 0.5};
  const uint32_t p = pixel_pattern(x, y, 0);
  const uint32_t n_total = static_cast<uint32_t>(count);
  const uint32_t m = static_cast<uint32_t>(std::sqrt(static_cast<double>(count)));
  const uint32_t n = (n_total + m - 1) / m;
  const uint32_t s = permute(static_cast<uint32_t>(index), n_total, p * 0x51633e2du);
  const uint32_t sx = permute(s % m, m, p * 0x68bc21ebu);
  const uint32_t sy = permute(s / m, n, p * 0x02e5be93u);
  const double jx = hashed_unit(s, p * 0x967a889bu);
  const double jy = hashed_unit(s, p * 0x368cc8b7u);
  return {(sx + (sy + jx) / n) / m, (s + jy) / n_total};
}

double sample_time(int x, int y, int index, int count, uint32_t frame) {
  if (count <= 1) return 0.5;
  const uint32_t p = pixel_pattern(x, y, frame + 0x9e3779b9u);
  const uint32_t n = static_cast<uint32_t>(count);
  const uint32_t stratum = permute(static_cast<uint32_t>(index), n, p * 0x2e5be93u);
  return (stratum + hashed_unit(static_cast<uint32_t>(index), p * 0x68bc21ebu)) / n;
}

}  // namespace quatray
