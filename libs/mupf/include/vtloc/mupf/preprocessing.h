#pragma once
// Visual point-cloud preprocessing before a filter step. All deterministic.
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

using Points = std::vector<geometry::Vector3>;

/// Drops points with a NaN or infinite coordinate.
Points remove_non_finite(const Points& points);

/// Keeps points within `radius` of `center` (e.g. the current estimate's position).
Points crop_sphere(const Points& points, const geometry::Vector3& center, double radius);

/// Voxel-grid downsampling: one point per occupied voxel of side `voxel` (the centroid of the
/// voxel's points), in order of first occurrence.
Points voxel_downsample(const Points& points, double voxel);

/// Statistical outlier removal: drops points whose mean distance to their k nearest neighbours
/// exceeds mean + std_ratio · std of that statistic over the cloud (a uniform grid accelerates
/// the neighbour search).
Points remove_statistical_outliers(const Points& points, int k, double std_ratio);

/// An evenly spaced subset of `count` points (indices ⌊i·size/count⌋), or all of them.
Points evenly_spaced_subset(const Points& points, std::size_t count);

}  // namespace vtloc::mupf
