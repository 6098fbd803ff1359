# libFuzzer targets, one per parser: fuzz_<name> from fuzz/<name>_fuzz.cpp (needs clang). scripts/test.sh
# runs each for a short fixed time from the seed corpus in fuzz/corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RIGFORGE_BUILD_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source IN LISTS fuzz_sources)
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" stem ${stem})
  add_executable(fuzz_${stem} ${source})
  target_link_libraries(fuzz_${stem} PRIVATE rigforge::io rigforge_options)
  target_link_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer,address)
endforeach()
