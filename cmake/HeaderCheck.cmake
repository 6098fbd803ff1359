# rigforge_add_header_check(TARGET <name> LIBRARIES <targets...>) compiles every public header on its own: one
# generated source per include/rigforge/<layer>/<file>.hpp that includes only that header, in an OBJECT
# library that is never unity-built (a batch would hide a header that relies on what another one included).
# A header that misses an include of its own fails the build (Eigen's excepted: it is precompiled, see below).
function(rigforge_add_header_check)
  cmake_parse_arguments(ARG "" "TARGET" "LIBRARIES" ${ARGN})
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/rigforge/*.hpp)
  set(sources)
  foreach(header IN LISTS headers)
    string(REGEX REPLACE "\\.hpp$" ".cpp" source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${header})
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n" @ONLY)
    list(APPEND sources ${source})
  endforeach()
  add_library(${ARG_TARGET} OBJECT ${sources})
  set_target_properties(${ARG_TARGET} PROPERTIES UNITY_BUILD OFF)
  # Parsing Eigen was most of each source's time (about 2 s of 2.5): it is precompiled once. A header that uses
  # Eigen without including it is not caught (nearly all get it through rigforge/core/math.hpp); every other
  # missing include still is.
  target_precompile_headers(${ARG_TARGET} PRIVATE <Eigen/Core> <Eigen/Geometry>)
  target_link_libraries(${ARG_TARGET} PRIVATE ${ARG_LIBRARIES} rigforge_options)
endfunction()
