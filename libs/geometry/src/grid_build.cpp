// Grid node values: exact queries per node, or a narrow band scanned from the triangles plus a
// coarse exact lattice. Both are deterministic and independent of the thread count (each node is
// written by one task; ties between triangles go to the lower face index).
#include "grid_build.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace vtloc::geometry::grid_build {
namespace {

void store(float* node, const Vector3& offset, double s) {
  node[0] = static_cast<float>(offset.x());
  node[1] = static_cast<float>(offset.y());
  node[2] = static_cast<float>(offset.z());
  node[3] = static_cast<float>(s);
}

Vector3 closest_on_segment(const Vector3& p, const Vector3& a, const Vector3& b) {
  const Vector3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

// Node values of one row along x from exact queries (the previous answer seeds the next).
void exact_row(const ExactBackend& exact, const Lattice& l, bool signed_distance, bool by_winding,
               int iy, int iz, std::vector<int>& winding, float* row) {
  if (by_winding) exact.winding_numbers_along_x(l.node(0, iy, iz), l.h, winding);
  ClosestPoint c;
  std::size_t face = 0;
  for (int ix = 0; ix < l.nx; ++ix) {
    const Vector3 x = l.node(ix, iy, iz);
    c = ix == 0 ? exact.closest(x, face) : exact.closest_from_hint(x, c.point, face, face);
    const double d = std::sqrt(c.squared_distance);
    double s = d;
    if (by_winding) {
      s = winding[static_cast<std::size_t>(ix)] != 0 ? -d : d;
    } else if (signed_distance) {
      s = exact.side(x, c.point, face) * d;
    }
    store(row + 4 * static_cast<std::size_t>(ix), c.point - x, s);
  }
}

}  // namespace

Vector3 closest_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                            const Vector3& c) {
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {  // degenerate: the nearest of the three edges
    const std::array<Vector3, 3> e = {closest_on_segment(p, a, b), closest_on_segment(p, b, c),
                                      closest_on_segment(p, c, a)};
    std::size_t best = 0;
    for (std::size_t k = 1; k < 3; ++k)
      if ((e[k] - p).squaredNorm() < (e[best] - p).squaredNorm()) best = k;
    return e[best];
  }
  return a + ab * (vb / sum) + ac * (vc / sum);
}

void fill_exact(const ExactBackend& exact, const Lattice& l, bool signed_distance, float* nodes) {
  const bool by_winding = signed_distance && exact.sign_rule() == SignRule::winding_number;
  tbb::parallel_for(tbb::blocked_range<int>(0, l.nz), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> winding(by_winding ? l.nx : 0);
    for (int iz = r.begin(); iz != r.end(); ++iz)
      for (int iy = 0; iy < l.ny; ++iy)
        exact_row(exact, l, signed_distance, by_winding, iy, iz, winding,
                  nodes + 4 * ((static_cast<std::size_t>(iz) * l.ny + iy) * l.nx));
  });
}

void fill_narrow_band(const ExactBackend& exact, const Lattice& l, bool signed_distance,
                      double band, int coarse_factor, float* nodes) {
  if (!(band > 0.0) || coarse_factor < 1)
    throw std::invalid_argument("narrow band: band > 0 and coarse factor >= 1 required");
  const bool by_winding = signed_distance && exact.sign_rule() == SignRule::winding_number;
  const TriangleMesh& mesh = exact.mesh();
  const std::size_t faces = mesh.faces.size();
  const double band2 = band * band;

  // 1. The band: per z-slab of nodes, every triangle whose grown box reaches the slab.
  constexpr int kSlab = 4;
  const int slabs = (l.nz + kSlab - 1) / kSlab;
  struct Range {
    std::array<int, 3> lo, hi;
  };
  std::vector<Range> ranges(faces);
  std::vector<std::vector<std::uint32_t>> by_slab(static_cast<std::size_t>(slabs));
  for (std::size_t f = 0; f < faces; ++f) {
    const auto& t = mesh.faces[f];
    const Vector3 lo =
        mesh.vertices[t[0]].cwiseMin(mesh.vertices[t[1]]).cwiseMin(mesh.vertices[t[2]]) -
        Vector3::Constant(band);
    const Vector3 hi =
        mesh.vertices[t[0]].cwiseMax(mesh.vertices[t[1]]).cwiseMax(mesh.vertices[t[2]]) +
        Vector3::Constant(band);
    const std::array<int, 3> n = {l.nx, l.ny, l.nz};
    Range& r = ranges[f];
    bool empty = false;
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = std::max(0, static_cast<int>(std::ceil((lo[a] - l.origin[a]) / l.h)));
      r.hi[a] = std::min(n[a] - 1, static_cast<int>(std::floor((hi[a] - l.origin[a]) / l.h)));
      empty = empty || r.lo[a] > r.hi[a];
    }
    if (empty) continue;
    for (int s = r.lo[2] / kSlab; s <= r.hi[2] / kSlab; ++s)
      by_slab[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(f));
  }
  const std::size_t count = l.count();
  std::vector<float> best(count, static_cast<float>(band2));
  std::vector<std::int32_t> nearest(count, -1);
  tbb::parallel_for(tbb::blocked_range<int>(0, slabs), [&](const tbb::blocked_range<int>& r) {
    for (int s = r.begin(); s != r.end(); ++s) {
      const int z0 = s * kSlab, z1 = std::min(l.nz - 1, z0 + kSlab - 1);
      for (const std::uint32_t f : by_slab[static_cast<std::size_t>(s)]) {
        const auto& t = mesh.faces[f];
        const Vector3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const Vector3 normal = (b - a).cross(c - a);
        const double area2 = normal.norm();
        const Vector3 unit = area2 > 0.0 ? Vector3(normal / area2) : Vector3::Zero();
        const Range& g = ranges[f];
        for (int iz = std::max(z0, g.lo[2]); iz <= std::min(z1, g.hi[2]); ++iz) {
          for (int iy = g.lo[1]; iy <= g.hi[1]; ++iy) {
            const std::size_t row = (static_cast<std::size_t>(iz) * l.ny + iy) * l.nx;
            for (int ix = g.lo[0]; ix <= g.hi[0]; ++ix) {
              const Vector3 x = l.node(ix, iy, iz);
              // Farther than the band from the triangle's plane: farther from the triangle.
              if (std::abs(unit.dot(x - a)) >= band) continue;
              const double d2 = (closest_on_triangle(x, a, b, c) - x).squaredNorm();
              const std::size_t i = row + static_cast<std::size_t>(ix);
              const float d2f = static_cast<float>(d2);
              if (d2f < best[i] || (d2f == best[i] && nearest[i] >= 0 &&
                                    static_cast<std::int32_t>(f) < nearest[i])) {
                if (!(d2 < band2)) continue;
                best[i] = d2f;
                nearest[i] = static_cast<std::int32_t>(f);
              }
            }
          }
        }
      }
    }
  });

  // 2. The coarse lattice (covering the fine one) from exact queries.
  const int f = coarse_factor;
  Lattice coarse;
  coarse.origin = l.origin;
  coarse.h = f * l.h;
  coarse.nx = (l.nx - 1 + f - 1) / f + 1;
  coarse.ny = (l.ny - 1 + f - 1) / f + 1;
  coarse.nz = (l.nz - 1 + f - 1) / f + 1;
  coarse.nx = std::max(coarse.nx, 2);
  coarse.ny = std::max(coarse.ny, 2);
  coarse.nz = std::max(coarse.nz, 2);
  std::vector<float> coarse_nodes(4 * coarse.count());
  fill_exact(exact, coarse, signed_distance, coarse_nodes.data());

  // 3. Every fine node: exact in the band, interpolated from the coarse lattice elsewhere.
  tbb::parallel_for(tbb::blocked_range<int>(0, l.nz), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> winding(by_winding ? l.nx : 0);
    for (int iz = r.begin(); iz != r.end(); ++iz) {
      for (int iy = 0; iy < l.ny; ++iy) {
        const std::size_t row = (static_cast<std::size_t>(iz) * l.ny + iy) * l.nx;
        // Winding numbers sign a self-intersecting mesh: one ray per row with band nodes.
        if (by_winding && std::any_of(nearest.begin() + static_cast<std::ptrdiff_t>(row),
                                      nearest.begin() + static_cast<std::ptrdiff_t>(row + l.nx),
                                      [](std::int32_t n) { return n >= 0; }))
          exact.winding_numbers_along_x(l.node(0, iy, iz), l.h, winding);
        for (int ix = 0; ix < l.nx; ++ix) {
          const std::size_t i = row + static_cast<std::size_t>(ix);
          const Vector3 x = l.node(ix, iy, iz);
          float* out = nodes + 4 * i;
          if (nearest[i] >= 0) {
            const auto face = static_cast<std::size_t>(nearest[i]);
            const auto& t = mesh.faces[face];
            const Vector3 c = closest_on_triangle(x, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                  mesh.vertices[t[2]]);
            const double d = (c - x).norm();
            double s = d;
            if (by_winding)
              s = winding[static_cast<std::size_t>(ix)] != 0 ? -d : d;
            else if (signed_distance)
              s = exact.side(x, c, face) * d;
            store(out, c - x, s);
            continue;
          }
          const int cell[3] = {std::min(ix / f, coarse.nx - 2), std::min(iy / f, coarse.ny - 2),
                               std::min(iz / f, coarse.nz - 2)};
          const double t[3] = {(ix - cell[0] * f) / static_cast<double>(f),
                               (iy - cell[1] * f) / static_cast<double>(f),
                               (iz - cell[2] * f) / static_cast<double>(f)};
          double v[4] = {0.0, 0.0, 0.0, 0.0};
          for (int corner = 0; corner < 8; ++corner) {
            const int dx = corner & 1, dy = (corner >> 1) & 1, dz = corner >> 2;
            const double w =
                (dx ? t[0] : 1.0 - t[0]) * (dy ? t[1] : 1.0 - t[1]) * (dz ? t[2] : 1.0 - t[2]);
            if (w == 0.0) continue;
            const std::size_t j =
                (static_cast<std::size_t>(cell[2] + dz) * coarse.ny + cell[1] + dy) * coarse.nx +
                cell[0] + dx;
            for (int k = 0; k < 4; ++k) v[k] += w * coarse_nodes[4 * j + k];
          }
          for (int k = 0; k < 4; ++k) out[k] = static_cast<float>(v[k]);
        }
      }
    }
  });
}

}  // namespace vtloc::geometry::grid_build
