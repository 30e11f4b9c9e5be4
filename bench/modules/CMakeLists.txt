# vtloc-latency-bench: what the localizer daemon adds to a tracking step, measured against the
# same step in-process (needs vtloc-server and vtloc-localizer next to it).
add_executable(vtloc-latency-bench latency_bench.cpp)
target_link_libraries(vtloc-latency-bench PRIVATE vtloc_ports vtloc_mupf vtloc_geometry
  nlohmann_json::nlohmann_json Threads::Threads)
