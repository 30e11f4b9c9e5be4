# vtloc-gtruth-tracker: the ArUco board on the object in camera images -> the object's pose
# (libs/groundtruth) behind YARP-compatible ports; snapshots drawn and written with OpenCV.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtloc-gtruth-tracker ${sources})
target_link_libraries(vtloc-gtruth-tracker PRIVATE vtloc_groundtruth vtloc_ports vtloc_geometry
  opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads)
