# libs/geometry: see its headers under include/vtloc/geometry. (filled in by the geometry work)
