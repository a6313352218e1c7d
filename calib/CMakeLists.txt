# calib/data holds the reference data the product needs at run time, with provenance
# (calib/data/PROVENANCE.md) and the licences beside it. It is installed as share/renderview.
install(DIRECTORY data/ DESTINATION share/renderview)

add_subdirectory(ptc)
add_subdirectory(radiometric)
add_subdirectory(color)
add_subdirectory(mirror)
