# vtloc-controller against vtloc-simulator and vtloc-localizer as processes on loopback: one short
# trial of each scenario through the daemons against the simulator's ground truth, and the
# controller's refusals and faults. Each trial simulates about 20 s in real time.
vtloc_add_gtests(LABEL integration LIBS vtloc_ports vtloc_geometry vtloc_groundtruth nlohmann_json::nlohmann_json
  TIMEOUT 900)
