// Grid nearest-point backend: parallel deterministic build, branch-light trilinear lookup.
#include "vtloc/geometry/grid_backend.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif
#include <stdexcept>

#include "vtloc/geometry/mesh_ops.h"

namespace vtloc::geometry {

GridBackend::GridBackend(const TriangleMesh& mesh, const GridOptions& options)
    : GridBackend(std::make_shared<const ExactBackend>(mesh), options) {}

GridBackend::GridBackend(std::shared_ptr<const ExactBackend> exact, const GridOptions& options)
    : exact_(std::move(exact)) {
  if (!exact_) throw std::invalid_argument("grid backend needs an exact backend");
  if (!(options.margin >= 0.0) || !std::isfinite(options.margin)) {
    throw std::invalid_argument("grid margin must be >= 0");
  }
  if (!(options.cell_size > 0.0) && options.resolution < 2) {
    throw std::invalid_argument("grid resolution must be >= 2 (or give a cell size > 0)");
  }
  Eigen::AlignedBox3d box = bounding_box(exact_->mesh());
  box.min().array() -= options.margin;
  box.max().array() += options.margin;
  const double largest = box.sizes().maxCoeff();
  h_ = options.cell_size > 0.0 ? options.cell_size : largest / (options.resolution - 1);
  inv_h_ = 1.0 / h_;
  const Eigen::Vector3d cells = (box.sizes() * inv_h_).array().ceil();
  if ((cells.array() + 1.0).prod() > 4.0e8) {
    throw std::invalid_argument("grid too large (> 4e8 nodes); use a coarser cell size");
  }
  nx_ = static_cast<int>(cells.x()) + 1;
  ny_ = static_cast<int>(cells.y()) + 1;
  nz_ = static_cast<int>(cells.z()) + 1;
  // Centre the node lattice on the box so the margin is symmetric.
  origin_ = box.center() - 0.5 * h_ * cells;
  signed_ = options.signed_distance && exact_->is_closed();
  nodes_.resize(static_cast<std::size_t>(nx_) * ny_ * nz_);

  // One z-slab per task; each node is computed independently, so any schedule gives the same
  // bits.
  // One z-slab per task. Along each x row the previous node's answer seeds the tree search
  // (a large speed-up); rows start unseeded, so the values do not depend on the schedule.
  tbb::parallel_for(tbb::blocked_range<int>(0, nz_), [&](const tbb::blocked_range<int>& r) {
    for (int iz = r.begin(); iz != r.end(); ++iz) {
      for (int iy = 0; iy < ny_; ++iy) {
        ClosestPoint c;
        std::size_t face = 0;
        for (int ix = 0; ix < nx_; ++ix) {
          const Vector3 x = origin_ + h_ * Vector3(ix, iy, iz);
          c = ix == 0 ? exact_->closest(x, face)
                      : exact_->closest_from_hint(x, c.point, face, face);
          const double d = std::sqrt(c.squared_distance);
          const double s = signed_ ? exact_->side(x, c.point, face) * d : d;
          const Vector3 o = c.point - x;
          nodes_[(static_cast<std::size_t>(iz) * ny_ + iy) * nx_ + ix] = {
              static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z()),
              static_cast<float>(s)};
        }
      }
    }
  });
}

Eigen::AlignedBox3d GridBackend::bounds() const {
  return {origin_, origin_ + h_ * Vector3(nx_ - 1, ny_ - 1, nz_ - 1)};
}

double GridBackend::distance_error_bound() const {
  return 0.5 * std::sqrt(3.0) * h_ + 1e-6 * bounds().sizes().maxCoeff();
}

bool GridBackend::in_grid(const Vector3& q) const {
  float unused[4];
  return interpolate(q, unused);
}

inline bool GridBackend::interpolate(const Vector3& q, float out[4]) const {
  const double gx = (q.x() - origin_.x()) * inv_h_;
  const double gy = (q.y() - origin_.y()) * inv_h_;
  const double gz = (q.z() - origin_.z()) * inv_h_;
  // Written so that NaN fails the test too. The upper cell index is clamped below.
  if (!(gx >= 0.0 && gy >= 0.0 && gz >= 0.0 && gx <= nx_ - 1 && gy <= ny_ - 1 && gz <= nz_ - 1)) {
    return false;
  }
  blend(gx, gy, gz, out);
  return true;
}

inline void GridBackend::blend(double gx, double gy, double gz, float out[4]) const {
  const int ix = std::min(static_cast<int>(gx), nx_ - 2);
  const int iy = std::min(static_cast<int>(gy), ny_ - 2);
  const int iz = std::min(static_cast<int>(gz), nz_ - 2);
  const float tx = static_cast<float>(gx - ix);
  const float ty = static_cast<float>(gy - iy);
  const float tz = static_cast<float>(gz - iz);
  blend_cell((static_cast<std::size_t>(iz) * ny_ + iy) * nx_ + ix, tx, ty, tz, out);
}

inline void GridBackend::blend_cell(std::size_t index, float tx, float ty, float tz,
                                    float out[4]) const {
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx_), sz = sy * ny_;
  const Node* n = nodes_.data() + index;
  // A node is one aligned 4-float packet (ox, oy, oz, s): the trilinear blend runs on all four
  // channels at once (SSE/NEON), with the same per-channel operations as a scalar blend.
  using Packet = Eigen::Array4f;
  const auto load = [](const Node* p) {
    return Eigen::Map<const Packet, Eigen::Aligned16>(&p->ox);
  };
  const auto lerp = [](const Packet& a, const Packet& b, float t) -> Packet {
    return a + t * (b - a);
  };
  const Packet x00 = lerp(load(n), load(n + sx), tx);
  const Packet x10 = lerp(load(n + sy), load(n + sy + sx), tx);
  const Packet x01 = lerp(load(n + sz), load(n + sz + sx), tx);
  const Packet x11 = lerp(load(n + sz + sy), load(n + sz + sy + sx), tx);
  const Packet y0 = lerp(x00, x10, ty);
  const Packet y1 = lerp(x01, x11, ty);
  Eigen::Map<Packet> result(out);
  result = lerp(y0, y1, tz);
}

inline ClosestPoint GridBackend::lookup(const Vector3& q) const {
  float v[4];
  if (!interpolate(q, v)) return exact_->closest(q);
  const Vector3 o(v[0], v[1], v[2]);
  const double d = std::abs(static_cast<double>(v[3]));
  const double len = o.norm();
  ClosestPoint out;
  if (len > 1e-15) {
    out.point = q + (d / len) * o;
    out.squared_distance = d * d;
  } else {
    out.point = q + o;
    out.squared_distance = len * len;
  }
  return out;
}

ClosestPoint GridBackend::closest(const Vector3& query) const { return lookup(query); }

double GridBackend::squared_distance(const Vector3& query) const {
  return lookup(query).squared_distance;
}

void GridBackend::closest_batch(std::span<const Vector3> queries,
                                std::span<ClosestPoint> out) const {
  if (out.size() != queries.size()) throw std::invalid_argument("closest_batch: size mismatch");
  for (std::size_t i = 0; i < queries.size(); ++i) out[i] = lookup(queries[i]);
}

namespace {

// Four points at a time through one pose. Two implementations with the same IEEE operations in
// the same order (SSE2 packets on x86-64, plain loops elsewhere), so they give the same bits.
constexpr std::size_t kLanes = 4;

struct PoseMap {
  Matrix3 r, a;  // rotation R; A = Rᵀ / h
  Vector3 t, b;  // translation t; b = −(Rᵀ t + origin) / h, so that g = A p + b
};

// Grid coordinates g = A p + b of four points, their cells c = min(trunc g, lim) and fractions
// t = float(g − c) per axis; bit l of the result is set when point l is inside [0, gmax] (NaN
// counts as outside; the cells and fractions of outside points are meaningless).
struct Cells {
  alignas(16) double g[3][kLanes];
  alignas(16) int cell[3][kLanes];
  alignas(16) float t[3][kLanes];
};

inline unsigned grid_coordinates(const PoseMap& pm, const double* x, const double* y,
                                 const double* z, const double gmax[3], const int lim[3],
                                 Cells& out) {
#if defined(__SSE2__)
  unsigned inside = 0;
  __m128d g[3][2];
  for (std::size_t h = 0; h < 2; ++h) {
    const __m128d px = _mm_load_pd(x + 2 * h), py = _mm_load_pd(y + 2 * h),
                  pz = _mm_load_pd(z + 2 * h);
    __m128d ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
    for (int c = 0; c < 3; ++c) {
      g[c][h] = _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(pm.a(c, 0)), px),
                                                 _mm_mul_pd(_mm_set1_pd(pm.a(c, 1)), py)),
                                      _mm_mul_pd(_mm_set1_pd(pm.a(c, 2)), pz)),
                           _mm_set1_pd(pm.b[c]));
      _mm_store_pd(out.g[c] + 2 * h, g[c][h]);
      ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(g[c][h], _mm_setzero_pd()),
                                     _mm_cmple_pd(g[c][h], _mm_set1_pd(gmax[c]))));
    }
    inside |= static_cast<unsigned>(_mm_movemask_pd(ok)) << (2 * h);
  }
  for (int c = 0; c < 3; ++c) {
    __m128i i = _mm_unpacklo_epi64(_mm_cvttpd_epi32(g[c][0]), _mm_cvttpd_epi32(g[c][1]));
    const __m128i l = _mm_set1_epi32(lim[c]);
    const __m128i over = _mm_cmpgt_epi32(i, l);
    i = _mm_or_si128(_mm_and_si128(over, l), _mm_andnot_si128(over, i));
    _mm_store_si128(reinterpret_cast<__m128i*>(out.cell[c]), i);
    const __m128 t0 = _mm_cvtpd_ps(_mm_sub_pd(g[c][0], _mm_cvtepi32_pd(i)));
    const __m128 t1 =
        _mm_cvtpd_ps(_mm_sub_pd(g[c][1], _mm_cvtepi32_pd(_mm_shuffle_epi32(i, 0x0E))));
    _mm_store_ps(out.t[c], _mm_movelh_ps(t0, t1));
  }
  return inside;
#else
  unsigned inside = 0;
  for (std::size_t l = 0; l < kLanes; ++l) {
    bool ok = true;
    const double p[3] = {x[l], y[l], z[l]};
    for (int c = 0; c < 3; ++c) {
      const double g = ((pm.a(c, 0) * p[0] + pm.a(c, 1) * p[1]) + pm.a(c, 2) * p[2]) + pm.b[c];
      out.g[c][l] = g;
      ok = ok && g >= 0.0 && g <= gmax[c];
      if (ok) {  // (the cell of an outside point is not used)
        out.cell[c][l] = std::min(static_cast<int>(g), lim[c]);
        out.t[c][l] = static_cast<float>(g - out.cell[c][l]);
      }
    }
    inside |= static_cast<unsigned>(ok) << l;
  }
  return inside;
#endif
}

// From the blended (ox, oy, oz, s) of four points: h = p + R u with u = (|s| / |o|) o (u = o
// where |o| vanishes), and the squared distance (|s|² or |o|²).
inline void finish(const PoseMap& pm, const float v[kLanes][4], const double* x, const double* y,
                   const double* z, double* hx, double* hy, double* hz, double* sq) {
#if defined(__SSE2__)
  __m128 ox = _mm_load_ps(v[0]), oy = _mm_load_ps(v[1]), oz = _mm_load_ps(v[2]),
         s = _mm_load_ps(v[3]);
  _MM_TRANSPOSE4_PS(ox, oy, oz, s);
  const __m128 len2 =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(ox, ox), _mm_mul_ps(oy, oy)), _mm_mul_ps(oz, oz));
  const __m128 len = _mm_sqrt_ps(len2);
  const __m128 d = _mm_andnot_ps(_mm_set1_ps(-0.0f), s);
  const __m128 regular = _mm_cmpgt_ps(len, _mm_set1_ps(1e-15f));
  const __m128 ratio = _mm_div_ps(d, len);  // inf/NaN where not regular: not selected
  const __m128 scale =
      _mm_or_ps(_mm_and_ps(regular, ratio), _mm_andnot_ps(regular, _mm_set1_ps(1.0f)));
  const __m128 dist = _mm_or_ps(_mm_and_ps(regular, d), _mm_andnot_ps(regular, len));
  const __m128 u[3] = {_mm_mul_ps(scale, ox), _mm_mul_ps(scale, oy), _mm_mul_ps(scale, oz)};
  const double* p[3] = {x, y, z};
  double* out[3] = {hx, hy, hz};
  for (std::size_t h = 0; h < kLanes; h += 2) {
    const auto half = [h](__m128 f) { return _mm_cvtps_pd(h == 0 ? f : _mm_movehl_ps(f, f)); };
    const __m128d dd = half(dist);
    _mm_store_pd(sq + h, _mm_mul_pd(dd, dd));
    const __m128d ux = half(u[0]), uy = half(u[1]), uz = half(u[2]);
    for (int c = 0; c < 3; ++c) {
      const __m128d ru = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(pm.r(c, 0)), ux),
                                               _mm_mul_pd(_mm_set1_pd(pm.r(c, 1)), uy)),
                                    _mm_mul_pd(_mm_set1_pd(pm.r(c, 2)), uz));
      _mm_store_pd(out[c] + h, _mm_add_pd(_mm_load_pd(p[c] + h), ru));
    }
  }
#else
  for (std::size_t l = 0; l < kLanes; ++l) {
    const float ox = v[l][0], oy = v[l][1], oz = v[l][2];
    const float len = std::sqrt((ox * ox + oy * oy) + oz * oz);
    const float d = std::abs(v[l][3]);
    const bool regular = len > 1e-15f;
    const float scale = regular ? d / len : 1.0f;
    const double dd = regular ? d : len;
    sq[l] = dd * dd;
    const double u[3] = {scale * ox, scale * oy, scale * oz};
    const double p[3] = {x[l], y[l], z[l]};
    double* out[3] = {hx, hy, hz};
    for (int c = 0; c < 3; ++c)
      out[c][l] = p[c] + ((pm.r(c, 0) * u[0] + pm.r(c, 1) * u[1]) + pm.r(c, 2) * u[2]);
  }
#endif
}

}  // namespace

void GridBackend::closest_from_poses(std::span<const Pose> poses, std::span<const Vector3> points,
                                     double* points_out, std::size_t ld, double* squared_out,
                                     std::size_t squared_ld) const {
  constexpr std::size_t kBlock = 32;  // points per block, run through all poses
  const std::size_t m = points.size(), k = poses.size();
  if (m == 0 || k == 0) return;
  thread_local std::vector<PoseMap> maps;
  maps.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    PoseMap& pm = maps[j];
    pm.r = poses[j].rotation();
    pm.t = poses[j].position;
    pm.a = inv_h_ * pm.r.transpose();
    pm.b = -inv_h_ * (pm.r.transpose() * pm.t + origin_);
  }
  const double gmax[3] = {nx_ - 1.0, ny_ - 1.0, nz_ - 1.0};
  const int lim[3] = {nx_ - 2, ny_ - 2, nz_ - 2};
  Cells cells;
  alignas(16) double px[kBlock], py[kBlock], pz[kBlock];
  alignas(16) double hx[kLanes], hy[kLanes], hz[kLanes], sq[kLanes];
  alignas(16) float v[kLanes][4];
  for (std::size_t first = 0; first < m; first += kBlock) {
    const std::size_t count = std::min(kBlock, m - first);
    const std::size_t padded = (count + kLanes - 1) / kLanes * kLanes;
    for (std::size_t i = 0; i < padded; ++i) {
      const Vector3& p = points[first + std::min(i, count - 1)];  // pad with the last point
      px[i] = p.x();
      py[i] = p.y();
      pz[i] = p.z();
    }
    for (std::size_t j = 0; j < k; ++j) {
      const PoseMap& pm = maps[j];
      double* hout = points_out ? points_out + j * ld + 3 * first : nullptr;
      double* sqout = squared_out ? squared_out + j * squared_ld + first : nullptr;
      for (std::size_t g0 = 0; g0 < padded; g0 += kLanes) {
        const unsigned inside = grid_coordinates(pm, px + g0, py + g0, pz + g0, gmax, lim, cells);
        for (std::size_t l = 0; l < kLanes; ++l) {
          if (inside >> l & 1u) {
            const std::size_t index =
                (static_cast<std::size_t>(cells.cell[2][l]) * ny_ + cells.cell[1][l]) * nx_ +
                cells.cell[0][l];
            blend_cell(index, cells.t[0][l], cells.t[1][l], cells.t[2][l], v[l]);
          } else {
            v[l][0] = v[l][1] = v[l][2] = v[l][3] = 0.0f;
          }
        }
        finish(pm, v, px + g0, py + g0, pz + g0, hx, hy, hz, sq);
        const std::size_t lanes = std::min(kLanes, count - g0);
#if defined(__SSE2__)
        if (inside == 0xFu && lanes == kLanes) {  // the common case: whole group, all inside
          if (hout) {
            double* o = hout + 3 * g0;  // x0 y0 z0 x1 y1 z1 x2 y2 z2 x3 y3 z3
            for (std::size_t h = 0; h < kLanes; h += 2, o += 6) {
              const __m128d x = _mm_load_pd(hx + h), y = _mm_load_pd(hy + h),
                            z = _mm_load_pd(hz + h);
              _mm_storeu_pd(o, _mm_unpacklo_pd(x, y));
              _mm_storeu_pd(o + 2, _mm_shuffle_pd(z, x, 2));  // z_h, x_h+1
              _mm_storeu_pd(o + 4, _mm_unpackhi_pd(y, z));
            }
          }
          if (sqout) {
            _mm_storeu_pd(sqout + g0, _mm_load_pd(sq));
            _mm_storeu_pd(sqout + g0 + 2, _mm_load_pd(sq + 2));
          }
          continue;
        }
#endif
        for (std::size_t l = 0; l < lanes; ++l) {
          const std::size_t i = g0 + l;
          if (!(inside >> l & 1u)) {  // outside the grid: the exact backend
            const Vector3 q = pm.r.transpose() * (Vector3(px[i], py[i], pz[i]) - pm.t);
            const ClosestPoint c = exact_->closest(q);
            const Vector3 h = pm.r * c.point + pm.t;
            hx[l] = h.x();
            hy[l] = h.y();
            hz[l] = h.z();
            sq[l] = c.squared_distance;
          }
          if (hout) {
            hout[3 * i] = hx[l];
            hout[3 * i + 1] = hy[l];
            hout[3 * i + 2] = hz[l];
          }
          if (sqout) sqout[i] = sq[l];
        }
      }
    }
  }
}

double GridBackend::signed_distance(const Vector3& query) const {
  if (!signed_) throw std::logic_error("grid backend is unsigned (mesh not closed or signing off)");
  float v[4];
  if (!interpolate(query, v)) return exact_->signed_distance(query);
  return v[3];
}

Vector3 GridBackend::distance_gradient(const Vector3& query) const {
  float v[4];
  Vector3 o;  // query -> closest point
  double s;   // signed (or unsigned) distance
  if (interpolate(query, v)) {
    o = Vector3(v[0], v[1], v[2]);
    s = v[3];
  } else {
    std::size_t face = 0;
    const ClosestPoint c = exact_->closest(query, face);
    o = c.point - query;
    s = signed_ ? exact_->side(query, c.point, face) : 1.0;
  }
  const double len = o.norm();
  if (!(len > 0.0)) return Vector3::Zero();
  return (s < 0.0 ? 1.0 : -1.0) * o / len;
}

std::unique_ptr<NearestPointBackend> make_grid_backend(const TriangleMesh& mesh,
                                                       const GridOptions& options) {
  return std::make_unique<GridBackend>(mesh, options);
}

}  // namespace vtloc::geometry
