# rv_core: the dependency-light base shared by the firmware and the host tools
# (errors with context, logging, progress, atomic files, strict number parsing, data paths,
# SHA-256 through OpenSSL).
# It must never depend on OpenCV, Ceres, Embree, LibRaw or OpenEXR: the firmware links it.
configure_file(src/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
add_library(rv_core
  src/error.cpp
  src/logging.cpp
  src/progress.cpp
  src/atomic_file.cpp
  src/parse.cpp
  src/data_path.cpp
  src/toml_reader.cpp
  src/json_reader.cpp
  src/parallel_for.cpp
  src/sha256.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
target_include_directories(rv_core PUBLIC include)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
target_link_libraries(rv_core PUBLIC spdlog::spdlog nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus PRIVATE OpenSSL::Crypto)
rv_set_warnings(rv_core)
