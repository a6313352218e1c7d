rv_add_test_suite(rv_test_firmware SOURCES rig_config_test.cpp LIBS rv_rig_config)
target_compile_definitions(rv_test_firmware PRIVATE RV_RIGS_DIR="${PROJECT_SOURCE_DIR}/rigs")

# rigd's command line: the shipped rig files check, the daemon refuses to pretend it runs,
# and bad input gives one sentence.
set(rv_rigs ${PROJECT_SOURCE_DIR}/rigs)
add_test(NAME rigd.check_sim COMMAND rigd --config ${rv_rigs}/sim.toml --check-config)
set_tests_properties(rigd.check_sim PROPERTIES PASS_REGULAR_EXPRESSION "rig 'sim' .* is valid")
# The field rig's socket group ("renderview") exists on a field rig, not here: checked with the
# group every machine has, and with one no machine has (--check-config checks the group exists
# on the machine it runs on, as rigd would at its start: issue 22).
add_test(NAME rigd.check_field_json
         COMMAND sh -c "sed 's/^group = \"renderview\"/group = \"root\"/' '${rv_rigs}/example-field-rig.toml' > '${CMAKE_CURRENT_BINARY_DIR}/field-root.toml' && '$<TARGET_FILE:rigd>' --config '${CMAKE_CURRENT_BINARY_DIR}/field-root.toml' --check-config --json")
set_tests_properties(rigd.check_field_json PROPERTIES PASS_REGULAR_EXPRESSION "\"id\": \"field-1\"")
add_test(NAME rigd.check_bad_group
         COMMAND sh -c "sed 's/^group = \"renderview\"/group = \"rv-no-such-group\"/' '${rv_rigs}/example-field-rig.toml' > '${CMAKE_CURRENT_BINARY_DIR}/field-bad-group.toml' && '$<TARGET_FILE:rigd>' --config '${CMAKE_CURRENT_BINARY_DIR}/field-bad-group.toml' --check-config")
set_tests_properties(rigd.check_bad_group PROPERTIES PASS_REGULAR_EXPRESSION "field 'control.group'.*'rv-no-such-group': no such group")
add_test(NAME rigd.missing_file COMMAND rigd --config ${rv_rigs}/no-such-rig.toml --check-config)
set_tests_properties(rigd.missing_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "^rigd: cannot open '.*no-such-rig.toml': No such file")
add_test(NAME rigd.usage COMMAND rigd --check-config)
set_tests_properties(rigd.usage PROPERTIES PASS_REGULAR_EXPRESSION "--config FILE is required")
