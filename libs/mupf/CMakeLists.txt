# libs/mupf: see its headers under include/vtloc/mupf. (filled in by the mupf work)
