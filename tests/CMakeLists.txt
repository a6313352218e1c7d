# Test suites: one doctest executable per area, each test case registered with CTest.
# Test data that the suites need is under tests/data (with provenance); the built-in
# reference data is found through RV_DATA_DIR like the tools find it.
set(RV_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_library(rv_test_main STATIC unit/test_main.cpp)
target_link_libraries(rv_test_main PUBLIC doctest::doctest)
target_include_directories(rv_test_main PUBLIC support)
target_compile_definitions(rv_test_main PUBLIC
  RV_TEST_DATA_DIR="${RV_TEST_DATA_DIR}"
  RV_SOURCE_DATA_DIR="${RV_SOURCE_DATA_DIR}")

# rv_add_test_suite(NAME SOURCES files... LIBS libs...)
function(rv_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE rv_test_main ${ARG_LIBS})
  rv_set_warnings(${name})
  # Each doctest case becomes a CTest test named <suite>.<case>, so `ctest -R spectral` works.
  doctest_discover_tests(${name}
    TEST_PREFIX "${name}."
    PROPERTIES ENVIRONMENT "RV_DATA_DIR=${RV_SOURCE_DATA_DIR}")
endfunction()

# The layering of docs/architecture.md (issue 23): the configure checks this build's library
# graph (cmake/RenderViewLibraryGraph.cmake) and so does this test; the pre-split graph of the
# tree (tests/data/layering) must fail it, naming the chain, or the check could not fail.
set(RV_LAYERING_CHECK -DRULES=${PROJECT_SOURCE_DIR}/cmake/layering-rules.txt
                      -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
set(RV_LAYERING_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
add_test(NAME architecture.layering_holds
         COMMAND ${RV_LAYERING_EXPECT} 0 "^[0-9]+ rules hold over [0-9]+ targets" --
                 ${CMAKE_COMMAND} -DGRAPH=${CMAKE_BINARY_DIR}/library-graph.txt ${RV_LAYERING_CHECK})
add_test(NAME architecture.layering_refuses_a_fitter_in_the_render_node
         COMMAND ${RV_LAYERING_EXPECT} 1
                 "^broken: render, unwarp, bundle and composite link models only: rv_render_scene -> rv_calib_color -> Ceres::ceres"
                 -- ${CMAKE_COMMAND} -DGRAPH=${CMAKE_CURRENT_SOURCE_DIR}/data/layering/pre-split-graph.txt
                 ${RV_LAYERING_CHECK})
add_test(NAME architecture.layering_refuses_calib3d_behind_unwarp
         COMMAND ${RV_LAYERING_EXPECT} 1
                 "^broken: render, unwarp, bundle and composite link models only: rv_unwarp -> rv_calib_mirror -> opencv_calib3d"
                 -- ${CMAKE_COMMAND} -DGRAPH=${CMAKE_CURRENT_SOURCE_DIR}/data/layering/pre-split-graph.txt
                 ${RV_LAYERING_CHECK})
add_test(NAME architecture.layering_refuses_host_code_in_the_firmware
         COMMAND ${RV_LAYERING_EXPECT} 1
                 "^broken: the firmware links no host code beyond core: rigd -> rv_rigd -> rv_image"
                 -- ${CMAKE_COMMAND} -DGRAPH=${CMAKE_CURRENT_SOURCE_DIR}/data/layering/pre-split-graph.txt
                 ${RV_LAYERING_CHECK})

if(RV_BUILD_HOST)
  # The picture of docs/architecture.md is the build's graph (tools/library_graph.py).
  add_test(NAME architecture.graph_document_current
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/library_graph.py ${CMAKE_BINARY_DIR}/library-graph.txt
                   --check ${PROJECT_SOURCE_DIR}/docs/architecture/library-graph.dot)
endif()

# No source comment points to a document that is not in the repository.
add_test(NAME architecture.doc_references_exist
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_doc_references.py ${PROJECT_SOURCE_DIR})

add_subdirectory(unit/core)
add_subdirectory(unit/firmware)
add_subdirectory(unit/firmware_gpio)
add_subdirectory(unit/firmware_camera)
add_subdirectory(unit/firmware_store)
add_subdirectory(unit/firmware_daemon)
add_subdirectory(unit/firmware_sensors)
add_subdirectory(unit/firmware_transport)
add_subdirectory(unit/firmware_sensor_sim)
add_subdirectory(unit/firmware_geodesy)
if(RV_BUILD_HOST)
  add_subdirectory(unit/spectral)
  add_subdirectory(unit/color)
  add_subdirectory(unit/image)
  add_subdirectory(unit/report)
  add_subdirectory(unit/sun)
  add_subdirectory(unit/atmosphere)
  add_subdirectory(unit/thermal)
  add_subdirectory(unit/raw)
  add_subdirectory(unit/ingest)
  add_subdirectory(unit/sphere)
  add_subdirectory(unit/skyfill)
  add_subdirectory(unit/lwir)
  add_subdirectory(unit/unwarp)
  add_subdirectory(unit/bundle)
  add_subdirectory(unit/brdf)
  add_subdirectory(unit/geometry)
  add_subdirectory(unit/batch)
  add_subdirectory(unit/render)
  add_subdirectory(unit/composite)
  add_subdirectory(unit/sim/world)
  add_subdirectory(unit/sim/optics)
  add_subdirectory(unit/sim/sensor)
  add_subdirectory(unit/sim/captures)
  add_subdirectory(unit/calib_ptc)
  add_subdirectory(unit/calib_radiometric)
  add_subdirectory(validation)
  add_subdirectory(unit/calib_color)
  add_subdirectory(unit/calib_mirror)
  add_subdirectory(cli)
endif()
