# libs/sim: see its headers under include/vtloc/sim. (filled in by the sim work)
