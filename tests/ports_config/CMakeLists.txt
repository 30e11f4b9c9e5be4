# Unit tests of the configuration/lifecycle half of libs/ports: ResourceFinder, RFModule,
# application XML.
vtloc_add_gtests(LABEL unit LIBS vtloc_ports TIMEOUT 120)
