# cmake -DBUILD=build-dir -DPREFIX=scratch-prefix -P verify_install.cmake
# `cmake --install` into a scratch prefix gives what the field guide's "Installing rigd on a
# rig" names: rigd and rigctl, the unit, the example rig file, and the guide the unit's
# Documentation= points to; the unit's header names where the example file really went.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
foreach(f bin/rigd bin/rigctl lib/systemd/system/rigd.service etc/renderview/rig.toml.example
          share/doc/renderview/guides/field-technician.md share/doc/renderview/formats/rig-config.md)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
file(READ "${PREFIX}/lib/systemd/system/rigd.service" unit)
# The unit was configured for the build's own prefix: compare what follows it.
if(NOT unit MATCHES "Documentation=file://[^\n]*/share/doc/renderview/guides/field-technician\\.md")
  message(FATAL_ERROR "rigd.service: Documentation= does not name the installed guide")
endif()
if(NOT unit MATCHES "cp [^\n]*/etc/renderview/rig\\.toml\\.example /etc/renderview/rig\\.toml")
  message(FATAL_ERROR "rigd.service: its header does not name the installed example rig file")
endif()
message("install: OK")
