# libs/settings: reading the library's assembly structs (mupf::LocalizationSetup, BackendSetup)
# from a ResourceFinder, shared by the localizer daemon and vtloc-localize --config.
vtloc_add_library(vtloc_settings DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS vtloc_ports vtloc_mupf)
