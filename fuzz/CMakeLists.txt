# libFuzzer targets, one per parser: fuzz_<name> from fuzz/<name>_fuzz.cpp (needs clang). scripts/test.sh
# runs each for a short fixed time from the seed corpus in fuzz/corpus/<name>/, scripts/fuzz-long.sh for as
# long as asked. Each target links the layer owning its reader: io for the character formats, armature for
# chain maps and name profiles, ik for armatures, rig for configs and mesh preparation, study for study files,
# batch for batch manifests.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RIGFORGE_BUILD_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source IN LISTS fuzz_sources)
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" stem ${stem})
  add_executable(fuzz_${stem} ${source})
  set(layer io)
  if(stem MATCHES "^(chain_map|name_profile)$")
    set(layer armature)
  elseif(stem STREQUAL "armature")
    set(layer ik)
  elseif(stem MATCHES "^(rigger_config|obj_mesh)$")
    set(layer rig)
  elseif(stem STREQUAL "study_file")
    set(layer study)
  elseif(stem STREQUAL "batch_manifest")
    set(layer batch)
  endif()
  target_link_libraries(fuzz_${stem} PRIVATE rigforge::${layer} rigforge::io rigforge_options)
  target_compile_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer,address)
endforeach()
