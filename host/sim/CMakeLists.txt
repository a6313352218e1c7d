# The virtual rig: a physically based simulator of the field rig with known truth. It must
# never reuse a model the pipeline fits (DESIGN.md, "Honest validation"):
#   world     sun, analytic sky, textured ground: the spectral radiance field (truth)
#   optics    exact ray tracing of parabolic mirrors seen by perspective cameras
#   sensor    spectral camera response, Bayer CFA, noise, ADC
#   captures  the capture kinds (mirror views, sphere series, targets, a day) and manifests
#   chart     a ColorChecker photographed by the simulated sensor, as calibrated radiance
add_subdirectory(world)
add_subdirectory(optics)
add_subdirectory(sensor)
add_subdirectory(captures)
add_subdirectory(chart)
