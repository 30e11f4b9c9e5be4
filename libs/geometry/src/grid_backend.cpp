// Grid nearest-point backend: parallel deterministic build, branch-light trilinear lookup.
#include "vtloc/geometry/grid_backend.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grid_build.h"
#include "grid_kernel.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/simd.h"

namespace vtloc::geometry {

GridBackend::GridBackend(const TriangleMesh& mesh, const GridOptions& options)
    : GridBackend(std::make_shared<const ExactBackend>(mesh), options) {}

GridBackend::GridBackend(std::shared_ptr<const ExactBackend> exact, const GridOptions& options)
    : exact_(std::move(exact)) {
  init_lattice(options);
  const grid_build::Lattice lattice{origin_, h_, nx_, ny_, nz_};
  if (band_ > 0.0) {
    grid_build::fill_narrow_band(*exact_, lattice, signed_, band_, coarse_factor_,
                                 &nodes_.front().ox);
  } else {
    grid_build::fill_exact(*exact_, lattice, signed_, &nodes_.front().ox);
  }
}

GridBackend::GridBackend(std::shared_ptr<const ExactBackend> exact, const GridOptions& options,
                         const std::function<void(std::span<float>)>& fill)
    : exact_(std::move(exact)) {
  init_lattice(options);
  fill(std::span<float>(&nodes_.front().ox, 4 * nodes_.size()));
}

std::span<const float> GridBackend::node_values() const {
  return {&nodes_.front().ox, 4 * nodes_.size()};
}

void GridBackend::init_lattice(const GridOptions& options) {
  if (!exact_) throw std::invalid_argument("grid backend needs an exact backend");
  if (!(options.margin >= 0.0) || !std::isfinite(options.margin)) {
    throw std::invalid_argument("grid margin must be >= 0");
  }
  if (!(options.band >= 0.0) || !std::isfinite(options.band) || options.coarse_factor < 1) {
    throw std::invalid_argument("grid band must be >= 0 and the coarse factor >= 1");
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
  far_field_ = options.far_field;
  if (options.band > 0.0) {
    band_ = options.band;
    coarse_factor_ = options.coarse_factor;
  }
  nodes_.resize(static_cast<std::size_t>(nx_) * ny_ * nz_);
}

Eigen::AlignedBox3d GridBackend::bounds() const {
  return {origin_, origin_ + h_ * Vector3(nx_ - 1, ny_ - 1, nz_ - 1)};
}

double GridBackend::distance_error_bound() const {
  return 0.5 * std::sqrt(3.0) * h_ + 1e-6 * bounds().sizes().maxCoeff();
}

double GridBackend::far_distance_error_bound() const {
  if (band_ == 0.0) return distance_error_bound();
  return 0.5 * std::sqrt(3.0) * (1 + coarse_factor_) * h_ + 1e-6 * bounds().sizes().maxCoeff();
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

ClosestPoint GridBackend::clamped_lookup(const Vector3& q) const {
  const Vector3 top = origin_ + h_ * Vector3(nx_ - 1, ny_ - 1, nz_ - 1);
  const Vector3 inside = q.cwiseMax(origin_).cwiseMin(top);
  float v[4];
  blend((inside.x() - origin_.x()) * inv_h_, (inside.y() - origin_.y()) * inv_h_,
        (inside.z() - origin_.z()) * inv_h_, v);
  const Vector3 o(v[0], v[1], v[2]);
  const double len = o.norm();
  ClosestPoint out;
  out.point = inside + (len > 1e-15 ? (std::abs(static_cast<double>(v[3])) / len) * o : o);
  out.squared_distance = (out.point - q).squaredNorm();
  return out;
}

ClosestPoint GridBackend::outside_closest(const Vector3& q) const {
  if (far_field_ == FarField::clamped && q.allFinite()) return clamped_lookup(q);
  return exact_->closest(q);
}

inline ClosestPoint GridBackend::lookup(const Vector3& q) const {
  float v[4];
  if (!interpolate(q, v)) return outside_closest(q);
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

void GridBackend::answer_outside(const void* context, const grid_kernel::PoseMap& pm,
                                 const double p[3], double h[3], double* squared) {
  const auto& grid = *static_cast<const GridBackend*>(context);
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = pm.r[i][j];
  const Vector3 t(pm.t[0], pm.t[1], pm.t[2]);
  const ClosestPoint c = grid.outside_closest(r.transpose() * (Vector3(p[0], p[1], p[2]) - t));
  const Vector3 root = r * c.point + t;
  h[0] = root.x();
  h[1] = root.y();
  h[2] = root.z();
  *squared = c.squared_distance;
}

void GridBackend::closest_from_poses(std::span<const Pose> poses, std::span<const Vector3> points,
                                     double* points_out, std::size_t ld, double* squared_out,
                                     std::size_t squared_ld) const {
  const std::size_t m = points.size(), k = poses.size();
  if (m == 0 || k == 0) return;
  thread_local std::vector<grid_kernel::PoseMap> maps;
  maps.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    grid_kernel::PoseMap& pm = maps[j];
    const Matrix3 r = poses[j].rotation();
    const Vector3& t = poses[j].position;
    const Matrix3 a = inv_h_ * r.transpose();
    const Vector3 b = -inv_h_ * (r.transpose() * t + origin_);
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) {
        pm.r[i][c] = r(i, c);
        pm.a[i][c] = a(i, c);
      }
      pm.t[i] = t[i];
      pm.b[i] = b[i];
    }
  }
  const grid_kernel::GridView grid{&nodes_.front().ox,
                                   static_cast<std::size_t>(nx_),
                                   static_cast<std::size_t>(ny_),
                                   {nx_ - 1.0, ny_ - 1.0, nz_ - 1.0},
                                   {nx_ - 2, ny_ - 2, nz_ - 2}};
  static_assert(sizeof(Vector3) == 3 * sizeof(double), "points are read as x y z triples");
  const grid_kernel::Batch batch{maps.data(),     k,   points.data()->data(), m,
                                 points_out,      ld,  squared_out,           squared_ld,
                                 &answer_outside, this};
  switch (simd_level()) {
    case SimdLevel::avx2:
      grid_kernel::run_avx2(grid, batch);
      break;
    case SimdLevel::sse2:
      grid_kernel::run_sse2(grid, batch);
      break;
    case SimdLevel::portable:
      grid_kernel::run_portable(grid, batch);
      break;
  }
}

double GridBackend::signed_distance(const Vector3& query) const {
  if (!signed_) throw std::logic_error("grid backend is unsigned (mesh not closed or signing off)");
  float v[4];
  if (!interpolate(query, v)) {
    // Outside the grid box is outside the object (the box holds the mesh's bounds).
    if (far_field_ == FarField::clamped && query.allFinite())
      return std::sqrt(clamped_lookup(query).squared_distance);
    return exact_->signed_distance(query);
  }
  return v[3];
}

Vector3 GridBackend::distance_gradient(const Vector3& query) const {
  float v[4];
  Vector3 o;  // query -> closest point
  double s;   // signed (or unsigned) distance
  if (interpolate(query, v)) {
    o = Vector3(v[0], v[1], v[2]);
    s = v[3];
  } else if (far_field_ == FarField::clamped && query.allFinite()) {
    const ClosestPoint c = clamped_lookup(query);
    o = c.point - query;
    s = 1.0;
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
