// vtloc-localizer: the object-localisation daemon (memory unscented particle filter) behind
// YARP-compatible ports. See localizer_module.h for the ports and conf/contexts/vtloc/
// localizer.ini for every setting.
#include "localizer_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-localizer: 6D object localisation from point clouds and contacts.

usage: vtloc-localizer [--from localizer.ini] [--context vtloc] [--key value] [--group::key value]

Configuration (ResourceFinder): --from FILE (default localizer.ini) in --context (default vtloc);
any key can be overridden on the command line, group keys as --filter::particles 300.
Unknown keys are errors. Main keys:
  name NAME           port prefix (default vtloc-localizer)
  mesh PRESET|FILE    object: thesis_box, rice_box, book, bottle, or a mesh file
  backend grid|exact  nearest-point backend (grid: grid_cell, grid_margin)
  period S            longest wait for input between cycles (a tracking step starts when its
                      contacts and velocity arrive), default 0.02 s
  localize_clouds N   localize on the union of the last N clouds (default 1)
  output_dir DIR      recordings go inside DIR (created; default: the working directory);
                      max_record_clouds N clouds are written per recording (default 1000)
  [filter]            measurement model and prior: particles, seed, visual_sigma,
                      tactile_sigma, prior_radius, ... (localisation; tracking's model too)
  [localize]          steps, points_per_step, sigma_start, max_points, voxel, viewpoint, ...
  [tracking]          particles, init_position_sigma, init_rotation_sigma_deg, process_noise,
                      push_cross_noise_ratio, estimate (mean|map), velocity_timeout, ...
  [matching]          frame (hand|root), duration (s, match's default), min_contacts

Ports (prefix /<name>):
  cloud:i     yarp::sig::PointCloud<DataXYZ>, or a Bottle of (x y z) points (m, root frame)
  contacts:i  Bottle of (x y z) contact points
  velocity:i  hand velocity: vx vy vz [wx wy wz [px py pz]] (m/s, rad/s, pivot in m),
              integrated over the messages' Stamps (arrival time when a message has none)
  estimate:o  x y z qx qy qz qw phi theta psi steps (envelope: seq, time)
  estimate/aux:o  the matching (auxiliary) filter's estimate during RPC match, same layout
  rpc         help, localize, stop, tactile-on [corrected], match [SECONDS], tactile-off,
              reset, get-estimate, set-particles N, status, record-start NAME, record-stop, quit

record-start NAME writes output_dir/NAME/steps.csv (a row per filter step: time, robot_time,
mode, pose, N_eff, points, contacts), cloud_NNN.ply with clouds.csv, and contacts.csv; NAME is
one folder name, refused when it exists or leads outside output_dir.

Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultContext("vtloc");
  rf.setDefaultConfigFile("localizer.ini");
  vtloc::localizer::LocalizerModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
