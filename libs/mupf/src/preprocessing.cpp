#include "vtloc/mupf/preprocessing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace vtloc::mupf {
namespace {

struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return static_cast<std::size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};
CellKey cell_of(const geometry::Vector3& p, double size) {
  return {static_cast<long long>(std::floor(p.x() / size)),
          static_cast<long long>(std::floor(p.y() / size)),
          static_cast<long long>(std::floor(p.z() / size))};
}

}  // namespace

Points remove_non_finite(const Points& points) {
  Points out;
  out.reserve(points.size());
  for (const auto& p : points)
    if (p.allFinite()) out.push_back(p);
  return out;
}

Points crop_sphere(const Points& points, const geometry::Vector3& center, double radius) {
  if (!(radius >= 0.0)) throw std::invalid_argument("crop_sphere: radius must be >= 0");
  Points out;
  for (const auto& p : points)
    if ((p - center).squaredNorm() <= radius * radius) out.push_back(p);
  return out;
}

Points voxel_downsample(const Points& points, double voxel) {
  if (!(voxel > 0.0)) throw std::invalid_argument("voxel_downsample: voxel must be > 0");
  std::unordered_map<CellKey, std::size_t, CellHash> index;
  std::vector<geometry::Vector3> sum;
  std::vector<int> count;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    auto [it, inserted] = index.try_emplace(cell_of(p, voxel), sum.size());
    if (inserted) {
      sum.push_back(p);
      count.push_back(1);
    } else {
      sum[it->second] += p;
      ++count[it->second];
    }
  }
  Points out(sum.size());
  for (std::size_t i = 0; i < sum.size(); ++i) out[i] = sum[i] / count[i];
  return out;
}

Points remove_statistical_outliers(const Points& points, int k, double std_ratio) {
  if (k < 1)
    throw std::invalid_argument("remove_statistical_outliers: k must be >= 1, got " +
                                std::to_string(k));
  if (points.size() <= static_cast<std::size_t>(k)) return points;
  // Grid with about 2 points per cell on average over the bounding box.
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const double volume = std::max(box.volume(), 1e-12);
  const double cell = std::cbrt(volume * 2.0 / static_cast<double>(points.size()));
  const double size = std::max(cell, 1e-6);
  std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> grid;
  for (std::size_t i = 0; i < points.size(); ++i) grid[cell_of(points[i], size)].push_back(i);
  std::vector<double> mean_d(points.size());
  std::vector<double> d;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CellKey c = cell_of(points[i], size);
    // Grow the searched cube of cells until it holds k neighbours that are provably the nearest
    // (their distance within the cube's inner radius), or the cube covers the whole box.
    for (long long r = 1;; ++r) {
      d.clear();
      for (long long x = c.x - r; x <= c.x + r; ++x)
        for (long long y = c.y - r; y <= c.y + r; ++y)
          for (long long z = c.z - r; z <= c.z + r; ++z) {
            auto it = grid.find({x, y, z});
            if (it == grid.end()) continue;
            for (std::size_t j : it->second)
              if (j != i) d.push_back((points[j] - points[i]).norm());
          }
      const double inner = static_cast<double>(r) * size;
      if (d.size() >= static_cast<std::size_t>(k)) {
        std::nth_element(d.begin(), d.begin() + (k - 1), d.end());
        if (d[static_cast<std::size_t>(k - 1)] <= inner || inner > box.diagonal().norm()) break;
      } else if (inner > box.diagonal().norm()) {
        break;
      }
    }
    std::partial_sort(
        d.begin(), d.begin() + std::min<std::ptrdiff_t>(k, static_cast<std::ptrdiff_t>(d.size())),
        d.end());
    double s = 0.0;
    const std::size_t kk = std::min<std::size_t>(static_cast<std::size_t>(k), d.size());
    for (std::size_t j = 0; j < kk; ++j) s += d[j];
    mean_d[i] = kk ? s / static_cast<double>(kk) : 0.0;
  }
  double mu = 0.0, var = 0.0;
  for (double v : mean_d) mu += v;
  mu /= static_cast<double>(mean_d.size());
  for (double v : mean_d) var += (v - mu) * (v - mu);
  const double threshold = mu + std_ratio * std::sqrt(var / static_cast<double>(mean_d.size()));
  Points out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (mean_d[i] <= threshold) out.push_back(points[i]);
  return out;
}

Points evenly_spaced_subset(const Points& points, std::size_t count) {
  if (count >= points.size()) return points;
  Points out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = points[i * points.size() / count];
  return out;
}

}  // namespace vtloc::mupf
