#pragma once
// A plain point cloud and its files: PLY (ascii, binary_little_endian) and contact CSV.
#include <string>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::geometry {

struct PointCloud {
  std::vector<Vector3> points;
  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

/// Reads the "vertex" element of a PLY file (ascii or binary_little_endian): the float or double
/// properties x, y, z; any other properties and elements are skipped. Throws std::runtime_error
/// naming the file and the problem (bad header, missing x/y/z, unsupported format, truncated
/// data, non-numeric value).
PointCloud read_ply_cloud(const std::string& path);

enum class PlyFormat { ascii, binary_little_endian };
/// Writes x, y, z as double properties.
void write_ply_cloud(const PointCloud& cloud, const std::string& path,
                     PlyFormat format = PlyFormat::binary_little_endian);

/// Contact points, one "x,y,z" per line (spaces allowed around values); an optional first line
/// that is not numeric is a header; blank lines and lines starting with '#' are skipped.
/// Throws std::runtime_error naming the file and line.
PointCloud read_contacts_csv(const std::string& path);
void write_contacts_csv(const PointCloud& cloud, const std::string& path);

/// Applies a pose to every point.
PointCloud transformed(const PointCloud& cloud, const Pose& pose);

}  // namespace vtloc::geometry
