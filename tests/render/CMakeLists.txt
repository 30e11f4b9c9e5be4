# The private Xvfb behind off-screen rendering (needs the xvfb package, as the viewer does).
vtloc_add_gtests(LABEL unit LIBS vtloc_render TIMEOUT 60)
