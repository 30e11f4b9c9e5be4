#pragma once
// Simulated localisation scenarios with ground truth: a visible-side cloud from a viewpoint (ray
// cast, with occlusion), Gaussian noise and uniform outliers, or contact points on the surface.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <random>
#include <string>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/ray_caster.h"
#include "vtloc/geometry/sampling.h"
#include "vtloc/mupf/free_space.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/localizer.h"

namespace vtloc::test {

/// The camera of every visual trial (root frame).
inline const geometry::Vector3 kCamera(0.0, 0.0, 0.3);

struct Object {
  std::string name;
  geometry::TriangleMesh mesh;
  mupf::ObjectModel model;  // as the tools and the localizer build it, with kCamera
  std::shared_ptr<const geometry::ExactBackend> exact;
  std::shared_ptr<const geometry::GridBackend> grid;
  std::unique_ptr<geometry::RayCaster> caster;
  geometry::SymmetryGroup symmetries;
};

inline std::string data_dir() {
  const char* d = std::getenv("VTLOC_DATA_DIR");
  return d ? d : "data";
}

/// An object from its mesh: the model the tools and the localizer build (exact backend, grid with
/// the default BackendSetup, free space seen from kCamera) and a ray caster.
inline std::unique_ptr<Object> make_object(const std::string& name, geometry::TriangleMesh mesh,
                                           geometry::SymmetryGroup symmetries,
                                           const mupf::BackendSetup& backend = {}) {
  auto o = std::make_unique<Object>();
  o->name = name;
  o->mesh = std::move(mesh);
  o->model = mupf::build_object_model(o->mesh, backend, kCamera);
  o->exact = o->model.exact;
  o->grid = o->model.grid;
  o->caster = std::make_unique<geometry::RayCaster>(*o->exact);
  o->symmetries = std::move(symmetries);
  return o;
}

/// `spec` is a preset name or a libcgal-demo mesh name (rescaled to 0.2 m largest side).
inline std::unique_ptr<Object> load_object(const std::string& spec,
                                           const mupf::BackendSetup& backend = {}) {
  return make_object(spec,
                     geometry::is_preset(spec)
                         ? geometry::make_preset(spec)
                         : geometry::resolve_object(data_dir() + "/meshes/" + spec + ".off", 0.2),
                     geometry::symmetries_for_object(spec), backend);
}

/// Localiser options for a visual trial: free-space term (the grid's signed distance, or rays
/// for an open mesh), and the final refinement on the exact backend.
inline mupf::LocalizerOptions visual_options(const Object& o) {
  mupf::LocalizerOptions opt;
  opt.steps =
      24;  // fewer than the CLI's 30 to keep the suite short; VTLOC_ACCURACY_STEPS overrides
  if (const char* s = std::getenv("VTLOC_ACCURACY_STEPS")) opt.steps = std::atoi(s);
  opt.refine_backend = o.exact;
  opt.free_space = *o.model.free_space;
  return opt;
}

struct Trial {
  geometry::Pose truth;
  std::vector<geometry::Vector3> cloud;
};

/// Truth: position within ±5 cm of (0.4, 0, 0.1) m; Euler ZYX angles uniform in ±π/2 (inside the
/// thesis prior). Camera at the root origin looking at the object; `points` visible samples,
/// `noise` m Gaussian per coordinate, a fraction `outliers` replaced by uniform points in a 0.3 m
/// cube around the object.
inline Trial make_visual_trial(const Object& o, std::uint64_t seed, std::size_t points = 800,
                               double noise = 0.005, double outliers = 0.05) {
  std::mt19937_64 g(seed * 7919 + 17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, noise);
  const double h = 0.5 * std::numbers::pi;
  Trial t;
  t.truth = geometry::Pose::from_euler_zyx(
      geometry::Vector3(0.4 + 0.05 * u(g), 0.05 * u(g), 0.1 + 0.05 * u(g)), h * u(g), h * u(g),
      h * u(g));
  const geometry::Vector3 camera_obj = t.truth.inverse_transform(kCamera);
  const auto samples = geometry::sample_visible(*o.caster, camera_obj, points, g);
  for (const auto& s : samples) {
    geometry::Vector3 p = t.truth.transform(s.point);
    if (std::uniform_real_distribution<double>(0, 1)(g) < outliers) {
      p = t.truth.position + 0.15 * geometry::Vector3(u(g), u(g), u(g));
    } else {
      p += geometry::Vector3(n(g), n(g), n(g));
    }
    t.cloud.push_back(p);
  }
  return t;
}

struct Outcome {
  double translation_error, rotation_error_deg, time_s;
  bool success() const { return translation_error < 0.01 && rotation_error_deg < 5.0; }
};

inline Outcome evaluate(const Object& o, const geometry::Pose& estimate,
                        const geometry::Pose& truth, double time_s) {
  return {
      geometry::translation_error(estimate, truth),
      geometry::symmetric_rotation_error(estimate, truth, o.symmetries) * 180.0 / std::numbers::pi,
      time_s};
}

}  // namespace vtloc::test
