# rv_atmosphere: the clear-sky solar spectrum (SPECTRL2, Bird & Riordan 1986), relative air
# mass (Kasten & Young 1989) and precipitable water from the met station (Gueymard 1994).
# Used by the bundle's sun and sky fill and by `rview clear-sky`.
add_library(rv_atmosphere STATIC
  src/spectrl2_table.cpp
  src/spectrl2.cpp
  src/air_mass.cpp)
target_include_directories(rv_atmosphere PUBLIC include PRIVATE src)
target_link_libraries(rv_atmosphere PUBLIC rv_core rv_spectral)
rv_set_warnings(rv_atmosphere)
