vtloc_add_gtests(LABEL unit LIBS vtloc_ports TIMEOUT 120)
