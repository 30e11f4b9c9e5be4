# Statistical localisation accuracy (Release only; label accuracy).
vtloc_add_gtests(LABEL accuracy LIBS vtloc_mupf vtloc_geometry TIMEOUT 900)
