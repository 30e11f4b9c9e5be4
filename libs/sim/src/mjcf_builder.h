#pragma once
// Generates the MJCF text of a Scenario. Names used here are looked up again by World.
#include <string>

#include "vtloc/sim/scenario.h"

namespace vtloc::sim::detail {

inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kObjectGeom = "object_geom";
inline constexpr const char* kTableGeom = "table";
inline constexpr const char* kWristBody = "wrist";

std::string tip_geom_name(Finger finger);
std::string joint_name(Finger finger, int link);  // link 0 proximal, 1 distal

/// Object pose in the world at start, after placing it on the table.
Pose initial_object_pose_world(const Scenario& scenario);

std::string build_mjcf(const Scenario& scenario);

}  // namespace vtloc::sim::detail
