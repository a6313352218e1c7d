# Host libraries, one folder per concept, each a static library rv_<folder>:
#   spectral  tabulated spectra, the built-in spectral library, bands and band averaging
#   color     CIE colour spaces, sRGB, colour differences
#   image     radiance images (planes per band + masks) and their EXR / PNG / TIFF / JSON I/O
#   report    run reports: JSON + CSV + PNG plots of error against run time
#   sun       solar position (NREL SPA)
#   atmosphere clear-sky solar spectrum (SPECTRL2), air mass, precipitable water
#   thermal   Planck radiance (spectral, band, response-weighted), brightness temperature
#   raw       raw files: DNG writing (libtiff), decoding (LibRaw), raw identity
#   ingest    rview ingest: session downloads verified, camera-card files matched
#   sphere    the latitude-longitude sphere of radiance (provenance, uncertainty)
#   skyfill   sun disk, aureole and blind-spot fill of a sphere map, closure
#   lwir      tripod LWIR frames stitched into a sphere map, zenith filled
#   unwarp    mirror images resampled into the sphere map, hemispheres merged
#   bundle    one capture's calibrated hemisphere bundle (bundle.json, sky.exr, at-range)
#   brdf      coatings: BRDF models and the coatings database
#   geometry  triangle meshes, Embree ray queries, coating maps, the built-in vehicle
#   render    the renderer: equation (1) over the measured field, scene files, outputs
#   sim       the virtual rig (see sim/CMakeLists.txt)
#   cli       the rview executable and its subcommands
find_package(Threads REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_subdirectory(spectral)
add_subdirectory(color)
add_subdirectory(image)
add_subdirectory(report)
add_subdirectory(sun)
add_subdirectory(atmosphere)
add_subdirectory(thermal)
add_subdirectory(raw)
add_subdirectory(ingest)
add_subdirectory(sphere)
add_subdirectory(skyfill)
add_subdirectory(lwir)
add_subdirectory(unwarp)
add_subdirectory(bundle)
add_subdirectory(brdf)
add_subdirectory(geometry)
add_subdirectory(batch)
add_subdirectory(render)
add_subdirectory(composite)
add_subdirectory(sim)
add_subdirectory(cli)
