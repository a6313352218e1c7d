# rv_geometry: triangle meshes (assimp loading, binary PLY writing, checks), Embree 3 ray
# queries, the camouflage coating map and the built-in procedural vehicle (issue 10).
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
add_library(rv_geometry STATIC
  src/mesh_checks.cpp
  src/mesh_io.cpp
  src/ply_binary.cpp
  src/ray_scene.cpp
  src/rigid_transform.cpp
  src/coating_map.cpp
  src/tank_model.cpp
  src/camouflage_map.cpp)
target_include_directories(rv_geometry PUBLIC include PRIVATE src)
target_link_libraries(rv_geometry PUBLIC rv_core PRIVATE embree assimp::assimp spdlog::spdlog opencv_core opencv_imgcodecs)
rv_set_warnings(rv_geometry)

# rv_bench_geometry: closest-hit and occlusion rays per second on the built-in tank (issue 10),
# built only where Google Benchmark is installed:
#   rv_bench_geometry --benchmark_min_time=1
find_package(benchmark QUIET)
if(TARGET benchmark::benchmark)
  add_executable(rv_bench_geometry bench/ray_bench.cpp)
  target_link_libraries(rv_bench_geometry PRIVATE rv_geometry benchmark::benchmark)
  rv_set_warnings(rv_bench_geometry)
endif()
