# rv_batch: batch files for perception studies (issue 11): one scene file expanded over
# coatings × ranges × bundles into numbered items, and the manifest (CSV + JSON) of the set.
# It knows nothing of the renderer: an item's scene is TOML that `rview render` reads.
add_library(rv_batch
  src/batch_file.cpp
  src/key_path.cpp
  src/toml_json.cpp
  src/expand.cpp
  src/item_scene.cpp
  src/rebase_paths.cpp
  src/csv.cpp
  src/manifest_check.cpp
  src/manifest_json.cpp
  src/manifest_csv.cpp)
target_include_directories(rv_batch PUBLIC include)
target_link_libraries(rv_batch PUBLIC rv_core nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus)
rv_set_warnings(rv_batch)
