# rview decode: command-line checks (included from tests/cli/CMakeLists.txt, which defines
# rv_cli_test, RVIEW and RV_CLI_OUT). Real files come from ../shared/data/raw; without it
# (a bare clone) only the cases that need no file run. Expected numbers: see
# tests/unit/raw/raw_decoder_test.cpp (raw-identify -v, unprocessed_raw, shared README).
set(RV_DECODE_RAW_DIR "${PROJECT_SOURCE_DIR}/../shared/data/raw")
set(RV_DECODE_OUT ${RV_CLI_OUT}/decode)
file(MAKE_DIRECTORY ${RV_DECODE_OUT})

rv_cli_test(decode_missing 1 "missing\\.nef: cannot open raw file" NO_FILE ${RV_DECODE_OUT}/missing.exr
  COMMAND ${RVIEW} decode ${RV_DECODE_OUT}/missing.nef -o ${RV_DECODE_OUT}/missing.exr)
rv_cli_test(decode_bad_layout 1 "field '--layout': unknown layout: expected one of planes, superpixel, demosaic, got 'bayer'"
  COMMAND ${RVIEW} decode ${RV_DECODE_OUT}/missing.nef -o ${RV_DECODE_OUT}/x.exr --layout bayer)
rv_cli_test(decode_bad_timeout 1 "field '--timeout'"
  COMMAND ${RVIEW} decode ${RV_DECODE_OUT}/missing.nef -o ${RV_DECODE_OUT}/x.exr --timeout -1)
rv_cli_test(decode_needs_output 2 "--output is required"
  COMMAND ${RVIEW} decode ${RV_DECODE_OUT}/missing.nef)
string(REPEAT "not a raw file. " 256 RV_DECODE_TEXT)  # longer than the headers LibRaw reads
file(WRITE ${RV_DECODE_OUT}/text.nef "${RV_DECODE_TEXT}")
rv_cli_test(decode_not_raw 1 "text\\.nef: not a raw file LibRaw can decode" NO_FILE ${RV_DECODE_OUT}/text.exr
  COMMAND ${RVIEW} decode ${RV_DECODE_OUT}/text.nef -o ${RV_DECODE_OUT}/text.exr --isolated)

if(EXISTS "${RV_DECODE_RAW_DIR}/canon-powershot-s40.crw")
  set(RV_CRW ${RV_DECODE_RAW_DIR}/canon-powershot-s40.crw)
  # (expect.sh greps line by line: one JSON key per case)
  rv_cli_test(decode_crw_json_white 0 "\"white_level_dn\": 1023"
    COMMAND ${RVIEW} --json decode ${RV_CRW} -o ${RV_DECODE_OUT}/s40.exr)
  rv_cli_test(decode_crw_json_saturated 0 "\"saturated_photosites\": 5755"
    COMMAND ${RVIEW} --json decode ${RV_CRW} -o ${RV_DECODE_OUT}/s40-b.exr)
  rv_cli_test(decode_crw_human 0 "s40-superpixel\\.exr \\(superpixel, 1156 x 860\\): Canon PowerShot S40, 2312 x 1720 RGGB, black 32/32/32/32, white 1023, ISO 50"
    COMMAND ${RVIEW} decode ${RV_CRW} -o ${RV_DECODE_OUT}/s40-superpixel.exr --layout superpixel)
  rv_cli_test(decode_crw_isolated 0 "\"isolated\": true"
    COMMAND ${RVIEW} --json decode ${RV_CRW} -o ${RV_DECODE_OUT}/s40-isolated.exr --timeout 60)
  rv_cli_test(decode_crw_timeout 1 "canon-powershot-s40\\.crw: decode timed out after" NO_FILE ${RV_DECODE_OUT}/s40-timeout.exr
    COMMAND ${RVIEW} decode ${RV_CRW} -o ${RV_DECODE_OUT}/s40-timeout.exr --timeout 0.000001)
  rv_cli_test(decode_kdc_demosaic 0 "\\(demosaic, 848 x 976\\): Kodak DC120, 848 x 976 GRBG, black 0/0/0/0, white 510"
    COMMAND ${RVIEW} decode ${RV_DECODE_RAW_DIR}/kodak-dc120.kdc -o ${RV_DECODE_OUT}/dc120.exr --layout demosaic)
  rv_cli_test(decode_truncated_nef 1 "nikon-d70-truncated\\.nef: damaged or truncated raw data: LibRaw reported [0-9]+ data error"
    NO_FILE ${RV_DECODE_OUT}/d70.exr
    COMMAND ${RVIEW} decode ${RV_DECODE_RAW_DIR}/nikon-d70-truncated.nef -o ${RV_DECODE_OUT}/d70.exr)
  rv_cli_test(decode_truncated_dng 1 "canon-350d-truncated\\.dng: truncated: the raw data is 22 bytes for 3516 x 2328 photosites"
    NO_FILE ${RV_DECODE_OUT}/350d.exr
    COMMAND ${RVIEW} decode ${RV_DECODE_RAW_DIR}/canon-350d-truncated.dng -o ${RV_DECODE_OUT}/350d.exr)
  rv_cli_test(decode_jpeg_only 1 "nikon-d70s-jpeg-only\\.nef: is a JPEG image .*not a raw file"
    NO_FILE ${RV_DECODE_OUT}/d70s.exr
    COMMAND ${RVIEW} decode ${RV_DECODE_RAW_DIR}/nikon-d70s-jpeg-only.nef -o ${RV_DECODE_OUT}/d70s.exr)
  rv_cli_test(decode_truncated_isolated 1 "nikon-d70-truncated\\.nef: damaged or truncated raw data"
    NO_FILE ${RV_DECODE_OUT}/d70-isolated.exr
    COMMAND ${RVIEW} decode ${RV_DECODE_RAW_DIR}/nikon-d70-truncated.nef -o ${RV_DECODE_OUT}/d70-isolated.exr --isolated)
endif()
