# Unit tests of libs/mupf (fast; also run under ASan + UBSan).
vtloc_add_gtests(LABEL unit LIBS vtloc_mupf TIMEOUT 120)
