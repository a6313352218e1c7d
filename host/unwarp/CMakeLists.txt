# rv_unwarp: a mirror camera's calibrated radiance resampled into the latitude-longitude
# sphere of radiance (issue 8): the map (unified model + orientation, equal-solid-angle
# supersampling, blind spot / mount / rim masks) computed once per calibration and cached,
# its application per CFA channel with the mirror reflectance divided out, and the merge of
# the sky and ground hemispheres. Method: docs/reference/unwarping.md.
add_library(rv_unwarp STATIC
  src/unwarp_map.cpp
  src/unwarp_map_cache.cpp
  src/mirror_reflectance.cpp
  src/resample.cpp
  src/hemisphere_merge.cpp)
target_include_directories(rv_unwarp PUBLIC include)
target_link_libraries(rv_unwarp PUBLIC rv_core rv_image rv_sphere rv_calib_mirror_model
                      PRIVATE Threads::Threads opencv_core opencv_imgcodecs)
rv_set_warnings(rv_unwarp)

# rv_bench_unwarp: against cv::remap on the same map (tools/bench/unwarp_bench.sh).
find_package(benchmark QUIET)
if(TARGET benchmark::benchmark)
  add_executable(rv_bench_unwarp bench/unwarp_bench.cpp)
  target_link_libraries(rv_bench_unwarp PRIVATE rv_unwarp benchmark::benchmark opencv_core opencv_imgproc)
  rv_set_warnings(rv_bench_unwarp)
endif()
