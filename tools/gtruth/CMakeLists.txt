# vtloc-gtruth: object pose from an image of an ArUco grid board (ground truth), or a synthetic
# board image to try it without a camera.
add_executable(vtloc-gtruth main.cpp)
target_link_libraries(vtloc-gtruth PRIVATE vtloc_groundtruth vtloc_geometry
  nlohmann_json::nlohmann_json)
