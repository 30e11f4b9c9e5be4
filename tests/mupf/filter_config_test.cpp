// FilterConfig::validate names the bad field and value.
#include "vtloc/mupf/filter_config.h"

#include <gtest/gtest.h>

#include <functional>

using vtloc::mupf::FilterConfig;

namespace {
std::string error_of(const std::function<void(FilterConfig&)>& edit) {
  FilterConfig c;
  edit(c);
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(FilterConfig, DefaultsAreValid) { EXPECT_NO_THROW(FilterConfig{}.validate()); }

TEST(FilterConfig, EachBadFieldIsNamed) {
  EXPECT_EQ(error_of([](auto& c) { c.particles = 0; }), "particles must be >= 1, got 0");
  EXPECT_NE(error_of([](auto& c) { c.unscented.alpha = 0; }).find("unscented.alpha"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.unscented.kappa = -7; }).find("unscented.kappa"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.process_noise[4] = -1; }).find("process_noise[4]"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.visual.sigma = 0; }).find("visual.sigma"), std::string::npos);
  EXPECT_NE(error_of([](auto& c) {
              c.tactile.outlier_probability = 1;
            }).find("tactile.outlier_probability"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.resample_threshold = 2; }).find("resample_threshold"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.memory_window = 0; }).find("memory_window"),
            std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.prior.radius = -1; }).find("prior.radius"), std::string::npos);
  EXPECT_NE(error_of([](auto& c) { c.burn_in_steps = -1; }).find("burn_in_steps"),
            std::string::npos);
}
