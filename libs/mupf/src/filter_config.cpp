#include "vtloc/mupf/filter_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtloc::mupf {
namespace {

template <typename T>
[[noreturn]] void fail(const std::string& field, const std::string& rule, const T& value) {
  std::ostringstream s;
  s << field << " must be " << rule << ", got " << value;
  throw std::invalid_argument(s.str());
}

void check_noise(const std::string& name, const ModalityNoise& n) {
  if (!(n.sigma > 0.0) || !std::isfinite(n.sigma)) fail(name + ".sigma", "> 0 and finite", n.sigma);
  if (!(n.outlier_probability >= 0.0 && n.outlier_probability < 1.0))
    fail(name + ".outlier_probability", "in [0, 1)", n.outlier_probability);
  if (!(n.outlier_density > 0.0) || !std::isfinite(n.outlier_density))
    fail(name + ".outlier_density", "> 0 and finite", n.outlier_density);
}

}  // namespace

void FilterConfig::validate() const {
  if (particles < 1) fail("particles", ">= 1", particles);
  if (!(unscented.alpha > 0.0) || !std::isfinite(unscented.alpha))
    fail("unscented.alpha", "> 0", unscented.alpha);
  if (!(unscented.beta >= 0.0) || !std::isfinite(unscented.beta))
    fail("unscented.beta", ">= 0", unscented.beta);
  if (!std::isfinite(unscented.kappa) ||
      !(unscented.alpha * unscented.alpha * (6.0 + unscented.kappa) > 0.0))
    fail("unscented.kappa", "such that alpha^2 (6 + kappa) > 0", unscented.kappa);
  for (int i = 0; i < 6; ++i)
    if (!(process_noise[i] >= 0.0) || !std::isfinite(process_noise[i]))
      fail("process_noise[" + std::to_string(i) + "]", ">= 0 and finite", process_noise[i]);
  check_noise("visual", visual);
  check_noise("tactile", tactile);
  if (!(robust_update_scale >= 0.0) || !std::isfinite(robust_update_scale))
    fail("robust_update_scale", ">= 0", robust_update_scale);
  if (!(resample_threshold >= 0.0 && resample_threshold <= 1.0))
    fail("resample_threshold", "in [0, 1]", resample_threshold);
  if (resample_min_step < 0) fail("resample_min_step", ">= 0", resample_min_step);
  if (burn_in_steps < 0) fail("burn_in_steps", ">= 0", burn_in_steps);
  if (memory_window < 1) fail("memory_window", ">= 1", memory_window);
  if (!(covariance_floor > 0.0) || !std::isfinite(covariance_floor))
    fail("covariance_floor", "> 0", covariance_floor);
  if (!prior.center.allFinite()) fail("prior.center", "finite", prior.center.transpose());
  if (!(prior.radius >= 0.0) || !std::isfinite(prior.radius))
    fail("prior.radius", ">= 0", prior.radius);
  if (!std::isfinite(prior.kernel_scale)) fail("prior.kernel_scale", "finite", prior.kernel_scale);
}

const char* to_string(Modality m) { return m == Modality::visual ? "visual" : "tactile"; }

const char* to_string(MemoryMode m) {
  switch (m) {
    case MemoryMode::off:
      return "off";
    case MemoryMode::static_object:
      return "static";
    case MemoryMode::motion_compensated:
      return "motion_compensated";
  }
  return "?";
}

const char* to_string(PriorRotation r) { return r == PriorRotation::thesis ? "thesis" : "full"; }

}  // namespace vtloc::mupf
