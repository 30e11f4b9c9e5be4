// vtloc-sample-cloud: writes the part of an object visible from a viewpoint as a noisy PLY
// cloud with outliers, and prints the ground-truth pose (JSON with --json).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/cli_flags.h"
#include "../common/cli_main.h"
#include "../common/cli_numbers.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/point_cloud.h"
#include "vtloc/geometry/sampling.h"

namespace vg = vtloc::geometry;

namespace {

constexpr const char* kHelp =
    R"(vtloc-sample-cloud: sample the visible side of an object as a noisy point cloud.

usage: vtloc-sample-cloud --object NAME|FILE --out cloud.ply [options]

  --object S         preset (box, thesis_box, rice_box, book, bottle) or a mesh file
                     (OFF/OBJ/PLY/STL; recentred at its bounding-box centre)
  --largest-dim M    rescale the object so its largest side is M metres
  --pose x,y,z,phi,theta,psi
                     object pose in the root frame (m, rad; R = Rz(phi) Ry(theta) Rx(psi));
                     default 0,0,0,0,0,0
  --viewpoint x,y,z  camera position in the root frame; default pose position + (0.5,0,0.4)
  --points N         number of points including outliers (default 1000)
  --noise SIGMA      Gaussian noise per coordinate on surface points, m (default 0)
  --outliers F       fraction of points replaced by outliers drawn uniformly in the posed
                     object's bounding box grown by 5 cm (default 0)
  --seed S           random seed (default 1)
  --ascii            write ASCII PLY (default binary little endian)
  --json             print the result as one JSON object
  --out FILE         output PLY file (required)
  --help             this text

Prints the ground-truth pose (position, quaternion xyzw, Euler ZYX) and the point counts.
)";

struct Args {
  std::string object;
  std::optional<double> largest_dim;
  std::vector<double> pose = {0, 0, 0, 0, 0, 0};
  std::optional<std::vector<double>> viewpoint;
  long long points = 1000;
  double noise = 0.0;
  double outliers = 0.0;
  unsigned long long seed = 1;
  bool ascii = false;
  bool json = false;
  std::string out;
};

using vtloc::cli::parse_double;
using vtloc::cli::parse_list;

Args parse(int argc, char** argv) {
  Args a;
  const std::vector<std::string> valued = {"--object",    "--largest-dim", "--pose",
                                           "--viewpoint", "--points",      "--noise",
                                           "--outliers",  "--seed",        "--out"};
  for (int i = 1; i < argc; ++i) {
    const auto [flag, value] = vtloc::cli::next_flag(argc, argv, i, valued);
    if (flag == "--object") {
      a.object = value;
    } else if (flag == "--largest-dim") {
      a.largest_dim = parse_double(flag, value);
      if (*a.largest_dim <= 0) throw std::invalid_argument("--largest-dim must be > 0");
    } else if (flag == "--pose") {
      a.pose = parse_list(flag, value, 6);
    } else if (flag == "--viewpoint") {
      a.viewpoint = parse_list(flag, value, 3);
    } else if (flag == "--points") {
      const double n = parse_double(flag, value);
      if (n < 1 || n != std::floor(n) || n > 1e8) {
        throw std::invalid_argument("--points must be an integer in [1, 1e8]");
      }
      a.points = static_cast<long long>(n);
    } else if (flag == "--noise") {
      a.noise = parse_double(flag, value);
      if (a.noise < 0) throw std::invalid_argument("--noise must be >= 0");
    } else if (flag == "--outliers") {
      a.outliers = parse_double(flag, value);
      if (a.outliers < 0 || a.outliers > 1)
        throw std::invalid_argument("--outliers must be in [0, 1]");
    } else if (flag == "--seed") {
      const double s = parse_double(flag, value);
      if (s < 0 || s != std::floor(s) || s > 9.0e15) {
        throw std::invalid_argument("--seed must be a non-negative integer");
      }
      a.seed = static_cast<unsigned long long>(s);
    } else if (flag == "--out") {
      a.out = value;
    } else if (flag == "--ascii") {
      a.ascii = true;
    } else if (flag == "--json") {
      a.json = true;
    } else {
      throw std::invalid_argument("unknown argument '" + flag + "' (see --help)");
    }
  }
  if (a.object.empty()) throw std::invalid_argument("--object is required");
  if (a.out.empty()) throw std::invalid_argument("--out is required");
  return a;
}

int run(const Args& a) {
  const vg::TriangleMesh mesh = vg::resolve_object(a.object, a.largest_dim);
  const vg::Pose pose = vg::Pose::from_euler_zyx(vg::Vector3(a.pose[0], a.pose[1], a.pose[2]),
                                                 a.pose[3], a.pose[4], a.pose[5]);
  const vg::Vector3 view =
      a.viewpoint ? vg::Vector3((*a.viewpoint)[0], (*a.viewpoint)[1], (*a.viewpoint)[2])
                  : vg::Vector3(pose.position + vg::Vector3(0.5, 0, 0.4));
  const auto n_total = static_cast<std::size_t>(a.points);
  const auto n_out = static_cast<std::size_t>(std::llround(a.outliers * a.points));
  const std::size_t n_surface = n_total - n_out;

  std::mt19937_64 rng(a.seed);
  const vg::RayCaster caster(mesh);
  // Sampling happens in the object frame: bring the viewpoint there.
  const auto samples = vg::sample_visible(caster, pose.inverse_transform(view), n_surface, rng);
  if (samples.size() < n_surface) {
    throw std::runtime_error(
        "only " + std::to_string(samples.size()) + " of " + std::to_string(n_surface) +
        " visible points found: is the viewpoint inside or behind the object?");
  }
  vg::PointCloud cloud;
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const auto& s : samples) {
    vg::Vector3 p = pose.transform(s.point);
    if (a.noise > 0) p += a.noise * vg::Vector3(noise(rng), noise(rng), noise(rng));
    cloud.points.push_back(p);
  }
  Eigen::AlignedBox3d box = vg::bounding_box(vg::transformed(mesh, pose));
  box.min().array() -= 0.05;
  box.max().array() += 0.05;
  for (std::size_t i = 0; i < n_out; ++i) {
    vg::Vector3 p;
    for (int k = 0; k < 3; ++k) {
      p[k] = std::uniform_real_distribution<double>(box.min()[k], box.max()[k])(rng);
    }
    cloud.points.push_back(p);
  }
  std::shuffle(cloud.points.begin(), cloud.points.end(), rng);  // outliers not at the end
  vg::write_ply_cloud(cloud, a.out,
                      a.ascii ? vg::PlyFormat::ascii : vg::PlyFormat::binary_little_endian);

  const Eigen::Quaterniond& q = pose.orientation;
  const vg::Vector3 e = pose.euler_zyx();
  if (a.json) {
    nlohmann::json j;
    j["object"] = a.object;
    j["faces"] = mesh.faces.size();
    j["position"] = {pose.position.x(), pose.position.y(), pose.position.z()};
    j["quaternion_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
    j["euler_zyx"] = {e[0], e[1], e[2]};
    j["viewpoint"] = {view.x(), view.y(), view.z()};
    j["points"] = cloud.points.size();
    j["surface_points"] = n_surface;
    j["outliers"] = n_out;
    j["noise"] = a.noise;
    j["seed"] = a.seed;
    j["out"] = a.out;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "object        " << a.object << " (" << mesh.faces.size() << " faces)\n"
              << "position      " << pose.position.transpose() << " m\n"
              << "quaternion    " << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w()
              << " (xyzw)\n"
              << "euler_zyx     " << e.transpose() << " rad\n"
              << "viewpoint     " << view.transpose() << " m\n"
              << "points        " << cloud.points.size() << " (" << n_out << " outliers)\n"
              << "written       " << a.out << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return vtloc::cli::tool_main("vtloc-sample-cloud", kHelp, argc, argv,
                               [&] { return run(parse(argc, argv)); });
}
