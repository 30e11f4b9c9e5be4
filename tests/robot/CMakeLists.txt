# Unit tests of libs/robot: the robot ports' messages and the simulated robot's encoder offsets.
vtloc_add_gtests(LABEL unit LIBS vtloc_robot TIMEOUT 120)
