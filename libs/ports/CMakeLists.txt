# libs/ports: see its headers under include/vtloc/ports. (filled in by the ports work)
