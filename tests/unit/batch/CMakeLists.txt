rv_add_test_suite(rv_test_batch
  SOURCES batch_file_test.cpp expand_test.cpp item_scene_test.cpp csv_test.cpp manifest_test.cpp
          rebase_paths_test.cpp
  LIBS rv_batch)
