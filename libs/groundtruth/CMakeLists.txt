# libs/groundtruth: ArUco grid-board ground truth (board pose from a camera image, board -> box
# offset, synthetic board images for tests and demos). OpenCV (with the contrib aruco module,
# Debian's libopencv-dev) stays private except opencv_core for the optional cv::Mat header
# vtloc/groundtruth/opencv.h.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)

vtloc_add_library(vtloc_groundtruth DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS vtloc_geometry Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_aruco)
