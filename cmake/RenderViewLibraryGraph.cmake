# The library graph as CMake knows it, and the layering docs/architecture.md states, checked
# at every configure (issue 23).
#
# rv_write_library_graph(FILE) walks every target of the project (and the imported targets
# they link, through their INTERFACE_LINK_LIBRARIES) and writes one line per target and per
# link edge:
#   node <target> <folder relative to the source tree, "imported" or "external">
#   edge <from> <to>
# PRIVATE links count: a static library's private dependencies are linked into everything
# that links it, so a render node linking a library that links Ceres privately links Ceres.
# cmake/check_layering.cmake reads the file with cmake/layering-rules.txt; the same file,
# rendered by tools/library_graph.py, is the picture in docs/architecture.md.

function(_rv_collect_targets dir out_var)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _rv_collect_targets("${sub}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out_var} ${targets} PARENT_SCOPE)
endfunction()

# The target names in a link list: $<LINK_ONLY:x> is x; other generator expressions (per
# configuration, per language) and plain flags are left out.
function(_rv_link_names list out_var)
  set(names)
  foreach(item IN LISTS list)
    if(item MATCHES "^\\$<LINK_ONLY:([^>$]+)>$")
      set(item "${CMAKE_MATCH_1}")
    elseif(item MATCHES "\\$<" OR item MATCHES "^-")
      continue()
    endif()
    if(TARGET "${item}")
      get_target_property(aliased "${item}" ALIASED_TARGET)
      if(aliased)
        set(item "${aliased}")
      endif()
    endif()
    list(APPEND names "${item}")
  endforeach()
  set(${out_var} ${names} PARENT_SCOPE)
endfunction()

function(rv_write_library_graph file)
  _rv_collect_targets("${CMAKE_SOURCE_DIR}" work)
  set(seen)
  set(lines)
  while(work)
    list(POP_FRONT work target)
    if(target IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${target}")
    # A package's imported target is visible only in the folder that found the package (and
    # below); seen from here it is a name: an "external" node whose own links are not known.
    # The rules name the external libraries they forbid directly.
    if(NOT TARGET "${target}")
      string(REPLACE " " "_" name "${target}")
      list(APPEND lines "node ${name} external")
      continue()
    endif()
    get_target_property(type "${target}" TYPE)
    get_target_property(imported "${target}" IMPORTED)
    if(imported)
      set(where "imported")
      get_target_property(links "${target}" INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(where "${target}" SOURCE_DIR)
      file(RELATIVE_PATH where "${CMAKE_SOURCE_DIR}" "${where}")
      if(type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(links "${target}" INTERFACE_LINK_LIBRARIES)
      else()
        get_target_property(links "${target}" LINK_LIBRARIES)
      endif()
    endif()
    if(type STREQUAL "UTILITY")
      continue()
    endif()
    list(APPEND lines "node ${target} ${where}")
    if(links)
      _rv_link_names("${links}" names)
      foreach(dep IN LISTS names)
        string(REPLACE " " "_" dep_name "${dep}")
        list(APPEND lines "edge ${target} ${dep_name}")
        list(APPEND work "${dep}")
      endforeach()
    endif()
  endwhile()
  list(JOIN lines "\n" text)
  file(WRITE "${file}.tmp" "${text}\n")
  file(RENAME "${file}.tmp" "${file}")
endfunction()

# Writes the graph to BUILD/library-graph.txt and fails the configure when a rule of
# cmake/layering-rules.txt is broken, printing the chain of links that breaks it.
function(rv_check_library_layering)
  set(graph "${CMAKE_BINARY_DIR}/library-graph.txt")
  rv_write_library_graph("${graph}")
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -DGRAPH=${graph} -DRULES=${CMAKE_SOURCE_DIR}/cmake/layering-rules.txt
            -P "${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake"
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "The library graph breaks the layering of docs/architecture.md:\n${output}")
  endif()
  message(STATUS "Library layering: ${output}")
endfunction()
