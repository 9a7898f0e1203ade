#pragma once
// Small material grids for the FFT tests.
#include <cmath>

#include "sfrc/core/rng.hpp"
#include "sfrc/fft/material_grid.hpp"

namespace sfrc::fft::testing {

inline const Isotropic kMatrix{2.03e9, 0.33};
inline const Isotropic kFibre{72.5e9, 0.22};

inline MaterialGrid uniform_grid(std::size_t n, std::uint8_t phase = 0) {
  MaterialGrid g;
  g.shape.n = {n, n, n};
  g.spacing = {1e-6, 1e-6, 1e-6};
  g.phase.assign(g.shape.voxels(), phase);
  g.phases = {kMatrix, kFibre};
  return g;
}

// Layers normal to x: phase 1 where i < layer_voxels.
inline MaterialGrid layered_grid(std::size_t nx, std::size_t nyz, std::size_t layer_voxels,
                                 const Isotropic& a = kMatrix, const Isotropic& b = kFibre) {
  MaterialGrid g;
  g.shape.n = {nx, nyz, nyz};
  g.spacing = {1e-6, 1e-6, 1e-6};
  g.phase.resize(g.shape.voxels());
  for (std::size_t v = 0; v < g.phase.size(); ++v) g.phase[v] = (v % nx) < layer_voxels ? 1 : 0;
  g.phases = {a, b};
  return g;
}

// A centred sphere of radius r voxels.
inline MaterialGrid sphere_grid(std::size_t n, double r) {
  MaterialGrid g = uniform_grid(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        const double x = i + 0.5 - n / 2.0, y = j + 0.5 - n / 2.0, z = k + 0.5 - n / 2.0;
        if (x * x + y * y + z * z <= r * r) g.phase[(k * n + j) * n + i] = 1;
      }
  return g;
}

// Random blobs of phase 1 (a few boxes), deterministic.
inline MaterialGrid random_grid(std::size_t nx, std::size_t ny, std::size_t nz, std::uint64_t seed) {
  MaterialGrid g;
  g.shape.n = {nx, ny, nz};
  g.spacing = {1e-6, 1e-6, 1e-6};
  g.phase.assign(g.shape.voxels(), 0);
  g.phases = {kMatrix, kFibre};
  Rng rng(seed);
  for (int b = 0; b < 6; ++b) {
    const std::size_t x0 = rng.below(nx), y0 = rng.below(ny), z0 = rng.below(nz);
    const std::size_t lx = 1 + rng.below(nx / 2), ly = 1 + rng.below(ny / 3 + 1), lz = 1 + rng.below(nz / 3 + 1);
    for (std::size_t k = 0; k < lz; ++k)
      for (std::size_t j = 0; j < ly; ++j)
        for (std::size_t i = 0; i < lx; ++i)
          g.phase[(((z0 + k) % nz) * ny + (y0 + j) % ny) * nx + (x0 + i) % nx] = 1;
  }
  return g;
}

}  // namespace sfrc::fft::testing
