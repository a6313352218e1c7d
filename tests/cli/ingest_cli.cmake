# rview ingest: command-line checks (included from tests/cli/CMakeLists.txt). The matching and
# the verification themselves are tested in rv_test_ingest on a real session store.
set(RV_INGEST_OUT ${RV_CLI_OUT}/ingest)
file(MAKE_DIRECTORY ${RV_INGEST_OUT}/not-a-session)
rv_cli_test(ingest_no_session 1 "no-such-session: no such session" NO_FILE ${RV_INGEST_OUT}/report.json
  COMMAND ${RVIEW} ingest ${RV_INGEST_OUT}/no-such-session -o ${RV_INGEST_OUT}/report.json)
rv_cli_test(ingest_not_a_session 1 "session.sqlite.*not a session" NO_FILE ${RV_INGEST_OUT}/report.json
  COMMAND ${RVIEW} ingest ${RV_INGEST_OUT}/not-a-session -o ${RV_INGEST_OUT}/report.json)
rv_cli_test(ingest_bad_tolerance 2 "tolerance" COMMAND ${RVIEW} ingest ${RV_INGEST_OUT}/not-a-session --tolerance -1)
rv_cli_test(ingest_help 0 "Verify a session's downloads" COMMAND ${RVIEW} ingest --help)
