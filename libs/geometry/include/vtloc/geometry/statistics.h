#pragma once
// Summary statistics of samples (errors, timings) for the tools, benchmarks and tests: one
// definition each, so that every reported median means the same. Empty samples give 0.
#include <vector>

namespace vtloc::geometry {

/// The middle value; for an even count the mean of the two middle values.
double median(std::vector<double> samples);
/// Nearest rank: the smallest value with at least a fraction q (0..1] of the samples at or
/// below it (q = 0.9: the 90th percentile).
double quantile(std::vector<double> samples, double q);
/// sqrt(mean(x^2)).
double rmse(const std::vector<double>& samples);

}  // namespace vtloc::geometry
