#pragma once
// Generates the MJCF text of a Scenario. Names used here are looked up again by World.
#include <string>
#include <vector>

#include "vtloc/sim/scenario.h"

namespace vtloc::sim::detail {

inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kObjectGeom = "object_geom";
inline constexpr const char* kTableGeom = "table";
/// Collision pieces of a layered object are named kObjectPiece + index, in MJCF geom group
/// kPieceGroup (rays of the cameras skip that group and hit the object's own triangles).
inline constexpr const char* kObjectPiece = "object_piece_";
inline constexpr int kPieceGroup = 3;
inline constexpr const char* kWristBody = "wrist";

std::string tip_geom_name(Finger finger);
std::string joint_name(Finger finger, int link);  // link 0 proximal, 1 distal

/// Object pose in the world at start, after placing it on the table.
Pose initial_object_pose_world(const Scenario& scenario);

/// MuJoCo collides with the convex hull of a mesh, which fills in every concavity (a bottle's
/// neck by several mm). A layered mesh — few distinct vertex heights, every non-horizontal face
/// spanning two consecutive heights (solids of revolution, prisms) — is exactly the union of
/// convex slabs, one per pair of consecutive heights: each returned entry lists the vertices of
/// the faces of one slab. Empty when the mesh is not layered or has a single slab (its hull is
/// then the whole mesh's).
std::vector<std::vector<std::size_t>> convex_slabs(const geometry::TriangleMesh& mesh);

std::string build_mjcf(const Scenario& scenario);

}  // namespace vtloc::sim::detail
