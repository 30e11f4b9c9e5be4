# Unit tests of libs/groundtruth (fast: a few synthetic 640x480 images).
vtloc_add_gtests(LABEL unit LIBS vtloc_groundtruth vtloc_sim vtloc_geometry opencv_core)
