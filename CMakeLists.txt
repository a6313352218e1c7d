cmake_minimum_required(VERSION 3.25)
project(RenderView VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Physics-based visual and infrared signatures of ground vehicles")

# RV_BUILD_HOST=OFF builds only the rig firmware (rigd, rigctl) and the dependency-free core,
# so the firmware can be built for an ARM board without OpenCV, Ceres, Embree, LibRaw or OpenEXR.
option(RV_BUILD_HOST "Build the host tools (rview) and their libraries" ON)
option(RV_BUILD_TESTS "Build the doctest test suites" ON)
option(RV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(RV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RenderViewWarnings)
include(RenderViewSanitizers)
include(RenderViewFuzzing)
include(RenderViewLibraryGraph)

# Where the built-in reference data (calib/data) lives. The executables look here unless
# RV_DATA_DIR is set in the environment; installed trees use share/renderview.
set(RV_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/calib/data")
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE RV_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE rv_git_result)
if(NOT rv_git_result EQUAL 0 OR RV_GIT_DESCRIBE STREQUAL "")
  set(RV_GIT_DESCRIBE "unknown")
endif()

# Dependencies shared by firmware and host: a JSON library, a TOML library, CLI11, spdlog.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)

if(RV_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  include(doctest)
endif()

add_subdirectory(host/core)
add_subdirectory(firmware)
if(RV_BUILD_HOST)
  add_subdirectory(host)
  add_subdirectory(calib)
endif()
if(RV_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The library graph against the layering docs/architecture.md states (issue 23).
rv_check_library_layering()
