# rview calib mirror: command-line checks (included from tests/cli/CMakeLists.txt, which
# defines rv_cli_test and RVIEW). The good case runs on Mei's ten real parabolic-mirror images
# in ../shared/data/omni and is added only when they are there; the bad inputs need no data:
# blank.pgm is a uniform grey image in which no chessboard can be found.
set(RV_MIRROR_OUT ${RV_CLI_OUT}/mirror)
file(MAKE_DIRECTORY ${RV_MIRROR_OUT}/report)
string(REPEAT "128 " 256 RV_MIRROR_ROW)
string(REPEAT "${RV_MIRROR_ROW}\n" 64 RV_MIRROR_ROWS)
file(WRITE ${RV_MIRROR_OUT}/blank.pgm "P2\n256 64\n255\n${RV_MIRROR_ROWS}")
set(RV_OMNI ${PROJECT_SOURCE_DIR}/../shared/data/omni)

rv_cli_test(calib_mirror_bad_pattern 1 "field '--pattern': bad chessboard pattern: expected COLUMNSxROWS"
  NO_FILE ${RV_MIRROR_OUT}/bad-pattern.json
  COMMAND ${RVIEW} calib mirror ${RV_MIRROR_OUT}/blank.pgm --pattern 8by6 --square 30
          -o ${RV_MIRROR_OUT}/bad-pattern.json)
rv_cli_test(calib_mirror_pattern_too_small 1 "field '--pattern': bad chessboard pattern.*got '1x6'"
  NO_FILE ${RV_MIRROR_OUT}/small-pattern.json
  COMMAND ${RVIEW} calib mirror ${RV_MIRROR_OUT}/blank.pgm --pattern 1x6 --square 30
          -o ${RV_MIRROR_OUT}/small-pattern.json)
rv_cli_test(calib_mirror_bad_square 1 "field '--square': bad chessboard square size"
  NO_FILE ${RV_MIRROR_OUT}/bad-square.json
  COMMAND ${RVIEW} calib mirror ${RV_MIRROR_OUT}/blank.pgm --pattern 8x6 --square 0
          -o ${RV_MIRROR_OUT}/bad-square.json)
rv_cli_test(calib_mirror_missing_file 1 "nope\\.jpg: cannot read image"
  NO_FILE ${RV_MIRROR_OUT}/missing.json
  COMMAND ${RVIEW} calib mirror ${RV_MIRROR_OUT}/blank.pgm ${RV_MIRROR_OUT}/nope.jpg --square 30
          -o ${RV_MIRROR_OUT}/missing.json)
rv_cli_test(calib_mirror_too_few 1 "too few views to calibrate the mirror.*blank\\.pgm: no 8x6 chessboard found"
  NO_FILE ${RV_MIRROR_OUT}/few.json
  COMMAND ${RVIEW} calib mirror ${RV_MIRROR_OUT}/blank.pgm --pattern 8x6 --square 30 -o ${RV_MIRROR_OUT}/few.json)
rv_cli_test(calib_mirror_no_images 2 "images is required"
  COMMAND ${RVIEW} calib mirror --square 30 -o ${RV_MIRROR_OUT}/none.json)

if(EXISTS ${RV_OMNI}/mei-parabolic-001.jpg)
  set(RV_MEI_IMAGES "")
  foreach(i 001 002 003 004 005 006 007 008 009 010)
    list(APPEND RV_MEI_IMAGES ${RV_OMNI}/mei-parabolic-${i}.jpg)
  endforeach()
  # Two real images detect fine but are still too few: the error says how many were usable.
  rv_cli_test(calib_mirror_two_real_images 1 "expected at least 3 usable chessboard views, got 2|at least 3 images"
    NO_FILE ${RV_MIRROR_OUT}/two.json
    COMMAND ${RVIEW} calib mirror ${RV_OMNI}/mei-parabolic-001.jpg ${RV_OMNI}/mei-parabolic-002.jpg
            --pattern 8x6 --square 30 -o ${RV_MIRROR_OUT}/two.json)
  # Cut JPEGs (issue 22, item 15): refused by name as truncated, whatever the cut, where
  # libjpeg would pad them with grey (80 %: a view silently lost; 50 %: "no chessboard").
  add_test(NAME cli.calib_mirror_cut_jpeg_setup
           COMMAND sh -c "n=$(wc -c < '${RV_OMNI}/mei-parabolic-001.jpg') && \
head -c $((n * 8 / 10)) '${RV_OMNI}/mei-parabolic-001.jpg' > '${RV_MIRROR_OUT}/cut80.jpg' && \
head -c $((n / 2)) '${RV_OMNI}/mei-parabolic-001.jpg' > '${RV_MIRROR_OUT}/cut50.jpg'")
  set_tests_properties(cli.calib_mirror_cut_jpeg_setup PROPERTIES FIXTURES_SETUP rv_mirror_cut)
  foreach(cut 80 50)
    rv_cli_test(calib_mirror_cut_jpeg_${cut} 1 "cut${cut}\\.jpg: cannot read image: .*truncated: the JPEG image data ends"
      NO_FILE ${RV_MIRROR_OUT}/cut${cut}.json
      COMMAND ${RVIEW} calib mirror ${RV_OMNI}/mei-parabolic-002.jpg ${RV_OMNI}/mei-parabolic-003.jpg
              ${RV_OMNI}/mei-parabolic-004.jpg ${RV_MIRROR_OUT}/cut${cut}.jpg --pattern 8x6 --square 30
              -o ${RV_MIRROR_OUT}/cut${cut}.json)
    set_tests_properties(cli.calib_mirror_cut_jpeg_${cut} PROPERTIES FIXTURES_REQUIRED rv_mirror_cut)
  endforeach()
  # All ten (one run: detection takes a few seconds per image): the top-level (2-space
  # indented) RMS is sub-pixel, 0.3775 px when measured (docs/validation/mirror.md).
  rv_cli_test(calib_mirror_mei 0 "^  \"rms_px\": 0\\.3[0-9]+,$"
    COMMAND ${RVIEW} --json calib mirror ${RV_MEI_IMAGES} --pattern 8x6 --square 30 -o ${RV_MIRROR_OUT}/mei.json
            --report-dir ${RV_MIRROR_OUT}/report)
endif()
