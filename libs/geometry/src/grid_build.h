#pragma once
// Filling the grid backend's nodes: (ox, oy, oz, s) per node, x fastest, four floats each.
#include <cstddef>

#include "vtloc/geometry/exact_backend.h"

namespace vtloc::geometry::grid_build {

struct Lattice {
  Vector3 origin;
  double h = 0.0;
  int nx = 0, ny = 0, nz = 0;
  Vector3 node(int ix, int iy, int iz) const { return origin + h * Vector3(ix, iy, iz); }
  std::size_t count() const { return static_cast<std::size_t>(nx) * ny * nz; }
};

/// Every node from an exact (CGAL) query, seeded along each x row; signs by the mesh's rule.
void fill_exact(const ExactBackend& exact, const Lattice& lattice, bool signed_distance,
                float* nodes);

/// Nodes closer than `band` to the surface from the triangles themselves (each triangle visits
/// the nodes of its bounding box grown by the band and keeps the nearer answer), so exact; the
/// others interpolated trilinearly from exact values on a lattice `coarse_factor` times coarser.
/// Signs by the mesh's rule (winding numbers: one ray per row that has band nodes).
void fill_narrow_band(const ExactBackend& exact, const Lattice& lattice, bool signed_distance,
                      double band, int coarse_factor, float* nodes);

/// The closest point of triangle (a, b, c) to p (Voronoi regions of its vertices, edges and
/// face); degenerate triangles fall back to the nearest of the three edges.
Vector3 closest_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c);

}  // namespace vtloc::geometry::grid_build
