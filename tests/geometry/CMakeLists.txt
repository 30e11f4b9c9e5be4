# Unit tests of libs/geometry (fast; also run under ASan+UBSan).
vtloc_add_gtests(LABEL unit LIBS vtloc_geometry)
