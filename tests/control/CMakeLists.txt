# Unit tests of libs/control (the phases without physics: plans, refusals, robot interface).
vtloc_add_gtests(LABEL unit LIBS vtloc_control vtloc_sim TIMEOUT 120)
