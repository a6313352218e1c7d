# rv_ingest: `rview ingest`, checking a session's tethered downloads against their recorded
# hashes and matching camera-card files to the captures of untethered cameras. Reads the
# session through the store's read-only SessionReader (it owns session.sqlite's schema: no
# SQL here), the rig file with rv_rig_config, raw headers with rv_raw.
add_library(rv_ingest
  src/session_catalogue.cpp
  src/card_matching.cpp
  src/ingest.cpp)
target_include_directories(rv_ingest PUBLIC include)
target_link_libraries(rv_ingest PUBLIC rv_core nlohmann_json::nlohmann_json
                      PRIVATE rv_raw rv_rig_config rv_session_store)
rv_set_warnings(rv_ingest)
