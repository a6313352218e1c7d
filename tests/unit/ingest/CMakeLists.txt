# rview ingest: the matching algorithm alone, and end to end on a session written by the
# real session store with a card of DNGs written by the real DNG writer.
rv_add_test_suite(rv_test_ingest
  SOURCES card_matching_test.cpp ingest_test.cpp
  LIBS rv_ingest rv_raw rv_session_store)
target_compile_definitions(rv_test_ingest PRIVATE RV_TEST_RIG="${PROJECT_SOURCE_DIR}/rigs/sim.toml")
