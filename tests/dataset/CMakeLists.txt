# Unit tests of libs/dataset: the dataset format against text written by hand from
# yarpdatadumper's rules, and the replay schedule.
vtloc_add_gtests(LABEL unit LIBS vtloc_dataset TIMEOUT 120)
