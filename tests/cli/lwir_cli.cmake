# rview lwir stitch: command-line checks (included from tests/cli/CMakeLists.txt). The
# stitching and the frame list are tested in rv_test_lwir.
set(RV_LWIR_OUT ${RV_CLI_OUT}/lwir)
file(MAKE_DIRECTORY ${RV_LWIR_OUT})
rv_cli_test(lwir_missing_list 1 "no-frames\\.toml" NO_FILE ${RV_LWIR_OUT}/sky.exr
  COMMAND ${RVIEW} lwir stitch ${RV_LWIR_OUT}/no-frames.toml -o ${RV_LWIR_OUT}/sky.exr)
rv_cli_test(lwir_bad_height 2 "height" COMMAND ${RVIEW} lwir stitch x.toml -o y.exr --height 1)
rv_cli_test(lwir_help 0 "tripod thermal frames" COMMAND ${RVIEW} lwir --help)
