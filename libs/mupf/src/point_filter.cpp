#include "vtloc/mupf/point_filter.h"

#include <stdexcept>

namespace vtloc::mupf {

PointFilter::PointFilter(FilterConfig config,
                         std::shared_ptr<const geometry::NearestPointBackend> backend)
    : backend_(std::move(backend)), core_(config), memory_(config.memory, config.memory_window) {
  if (!backend_) throw std::invalid_argument("point filter: no nearest-point backend");
}

ProximityNoise PointFilter::noise(Modality modality, double sigma_override) const {
  const ModalityNoise& n = core_.config().noise(modality);
  ProximityNoise p;
  p.sigma = sigma_override > 0.0 ? sigma_override : n.sigma;
  p.outlier_probability = n.outlier_probability;
  p.outlier_density = n.outlier_density;
  p.robust_update_scale = core_.config().robust_update_scale;
  return p;
}

StepResult PointFilter::step(const PointStep& s) {
  memory_.apply_motion(s.input.displacement);
  std::vector<ProximityModel> models;
  models.reserve(memory_.past().size() + 1);
  if (!s.points.empty())
    models.emplace_back(backend_, s.points, noise(s.modality, s.sigma),
                        s.modality == Modality::visual ? s.free_space : FreeSpace{});
  for (const MemoryEntry& e : memory_.past()) {
    // An annealing override applies to past sets of the same modality too, so that all terms of
    // one step share a temperature.
    const double sigma = e.modality == s.modality ? s.sigma : 0.0;
    models.emplace_back(backend_, e.points, noise(e.modality, sigma), e.free_space);
  }
  std::vector<const MeasurementModel*> weight_models;
  for (const auto& m : models) weight_models.push_back(&m);
  const MeasurementModel* update = s.points.empty() ? nullptr : &models.front();
  if (!update) weight_models.clear();
  // Without tempering every term of the window counts 1/W, so that each set counts once over
  // the W steps it stays (FilterConfig::memory_tempering).
  std::vector<double> exponents;
  if (!core_.config().memory_tempering && memory_.window() > 1 && memory_.mode() != MemoryMode::off)
    exponents.assign(weight_models.size(), 1.0 / memory_.window());
  const StepResult r = core_.step(update, weight_models, s.input, exponents);
  memory_.push(s.points, s.modality, s.free_space);
  return r;
}

double PointFilter::performance_index(const std::vector<geometry::Vector3>& points,
                                      const geometry::Pose& pose) const {
  if (points.empty()) return 0.0;
  return ProximityModel(backend_, points, noise(Modality::visual)).mean_distance(pose);
}

}  // namespace vtloc::mupf
