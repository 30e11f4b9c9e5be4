#pragma once
// Plain-format exports of a trial, so that external tools can replay it: every filter step
// (CSV), the clouds (PLY), the contacts (CSV) and the ground truth at every physics step (CSV).
#include <string>

#include "trial.h"

namespace vtloc::experiment {

/// Writes DIR/steps.csv; with `everything`, also the clouds, contacts and ground truth.
/// Throws std::runtime_error naming the file on I/O failure.
void export_trial(const TrialRecord& trial, const std::string& dir, bool everything);

}  // namespace vtloc::experiment
