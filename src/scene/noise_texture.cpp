#include "noise_texture.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace turbinenav::scene {

namespace {
constexpr int kMask = NoiseTexture::kSize - 1;

float smooth(float t) {
  return t * t * (3.0f - 2.0f * t);
}
}  // namespace

NoiseTexture::NoiseTexture(std::uint64_t seed, int octaves)
    : seed_(seed), texels_(kSize * kSize, 0.0f) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  float amplitude = 0.5f;
  float total = 0.0f;
  // Each octave is a lattice of random values with a period that divides kSize,
  // so the sum tiles seamlessly.
  for (int o = 0; o < octaves; ++o) {
    const int cells = 4 << o;
    const int step = kSize / cells;
    std::vector<float> lattice(cells * cells);
    for (float& v : lattice)
      v = uniform(rng);
    for (int y = 0; y < kSize; ++y) {
      const int cy = y / step;
      const float fy = smooth(static_cast<float>(y % step) / step);
      for (int x = 0; x < kSize; ++x) {
        const int cx = x / step;
        const float fx = smooth(static_cast<float>(x % step) / step);
        const float v00 = lattice[cy * cells + cx];
        const float v10 = lattice[cy * cells + (cx + 1) % cells];
        const float v01 = lattice[((cy + 1) % cells) * cells + cx];
        const float v11 = lattice[((cy + 1) % cells) * cells + (cx + 1) % cells];
        const float top = v00 + (v10 - v00) * fx;
        const float bottom = v01 + (v11 - v01) * fx;
        texels_[y * kSize + x] += amplitude * (top + (bottom - top) * fy);
      }
    }
    total += amplitude;
    amplitude *= 0.5f;
  }
  for (float& v : texels_)
    v /= total;
}

float NoiseTexture::sample(double u, double v) const {
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const float tu = static_cast<float>(u - fu);
  const float tv = static_cast<float>(v - fv);
  const int x0 = static_cast<int>(static_cast<long long>(fu) & kMask);
  const int y0 = static_cast<int>(static_cast<long long>(fv) & kMask);
  const int x1 = (x0 + 1) & kMask;
  const int y1 = (y0 + 1) & kMask;
  const float a = texels_[y0 * kSize + x0];
  const float b = texels_[y0 * kSize + x1];
  const float c = texels_[y1 * kSize + x0];
  const float d = texels_[y1 * kSize + x1];
  const float top = a + (b - a) * tu;
  const float bottom = c + (d - c) * tu;
  return top + (bottom - top) * tv;
}

}  // namespace turbinenav::scene
