// Tileable fractal value noise, the one texture source of the renderer
// (clouds, ground, sea). Deterministic for a seed.
#pragma once

#include <cstdint>
#include <vector>

namespace turbinenav::scene {

class NoiseTexture {
 public:
  static constexpr int kSize = 256;  // power of two: wrapping is a mask

  explicit NoiseTexture(std::uint64_t seed, int octaves = 5);

  // Bilinear lookup with wrap-around; texel units, roughly in [0, 1].
  float sample(double u, double v) const;
  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  std::vector<float> texels_;
};

}  // namespace turbinenav::scene
