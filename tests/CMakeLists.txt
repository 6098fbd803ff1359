# The GoogleTest suite: one executable per layer (test_<layer>) from tests/<layer>/*_test.cpp, linked to the
# layer it tests and to the shared test support (paths to real data, the glTF-Validator and Blender checks).
find_package(GTest REQUIRED)
include(GoogleTest)

set(RIGFORGE_VALIDATOR_DIR "${PROJECT_SOURCE_DIR}/build/tools/node_modules/gltf-validator" CACHE PATH
    "gltf-validator npm package folder")

add_library(rigforge_test_support STATIC support/test_paths.cpp support/gltf_validator.cpp
                                          support/blender_inspect.cpp)
target_include_directories(rigforge_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigforge_test_support PUBLIC rigforge::core GTest::gtest nlohmann_json::nlohmann_json
                                            PRIVATE rigforge_options)
target_compile_definitions(rigforge_test_support PRIVATE
  RIGFORGE_MODELS_DIR="${RIGFORGE_MODELS_DIR}"
  RIGFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RIGFORGE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  RIGFORGE_VALIDATOR_DIR="${RIGFORGE_VALIDATOR_DIR}")

# One precompiled header shared by every test executable (GoogleTest, Eigen, the standard containers): test
# sources are small, so parsing these headers was most of their compile time.
# GCC 12 reports false -Wstringop-overflow and -Warray-bounds inside libstdc++'s std::string in test sources (GCC bug
# 105651); the flag is on every test target and the precompiled header alike, so the header stays usable.
add_library(rigforge_test_options INTERFACE)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(rigforge_test_options INTERFACE -Wno-stringop-overflow -Wno-array-bounds)
endif()
# orocos KDL is built without AddressSanitizer: under ASan, Eigen aligns heap memory by hand and KDL's own
# destructors free it with plain free(), so tests that run KDL skip themselves in that build.
# Test sources of the sanitizer build are compiled without optimization (-O0 after the build's -O1): they are
# 40 % of that build's compile time and little of its run time, which the instrumented libraries spend.
if(RIGFORGE_SANITIZE)
  target_compile_definitions(rigforge_test_options INTERFACE RIGFORGE_SANITIZER_BUILD=1)
  target_compile_options(rigforge_test_options INTERFACE -O0)
endif()
add_library(rigforge_test_pch OBJECT support/test_pch.cpp)
target_link_libraries(rigforge_test_pch PRIVATE Eigen3::Eigen GTest::gtest GTest::gmock rigforge_options
                                                rigforge_test_options)
target_precompile_headers(rigforge_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <string>
                          <vector> <memory> <functional>)

# rigforge_add_tests(LAYER <libraries...> [OWN_EXECUTABLE <stems...>] [CLI_EXECUTABLE <stems...>] [CLI]) builds
# every tests/LAYER/*_test.cpp into one executable, test_LAYER (one link per layer instead of one per file), and
# registers each test case with CTest, labelled LAYER. A stem listed after OWN_EXECUTABLE gets an executable of its
# own (test_LAYER_STEM), for tests that need a different environment; one listed after CLI_EXECUTABLE too, for
# tests that run the command-line tool as a process (RIGFORGE_CLI_EXE is its path). Those, and every test of a
# layer marked CLI (it links the tool's code), are labelled "cli" instead and built only with the apps: a build
# without them (the sanitizer stage of scripts/test.sh) leaves them out; scripts/test-sanitizer-long.sh runs them
# under the sanitizers.
# Mesa's llvmpipe leaks a few bytes per GL context from frames LeakSanitizer cannot symbolize, so executables
# that render run without leak detection (ASan and UBSan still apply): the render layer and stems named "render"
# or "demo" (or ending so).
function(rigforge_add_test_executable target layer)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} rigforge_test_support GTest::gtest_main GTest::gmock
                                          rigforge_options rigforge_test_options)
  target_precompile_headers(${target} REUSE_FROM rigforge_test_pch)
  # Tests of a layer's internals include its private headers (src/<layer>/*.hpp) by file name.
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/src/${layer})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/${layer})
  endif()
  if(RIGFORGE_SANITIZE AND (layer STREQUAL "render" OR target MATCHES "_(render|demo)$"))
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${ARG_LABEL}
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${ARG_LABEL})
  endif()
endfunction()

function(rigforge_add_tests layer)
  cmake_parse_arguments(ARG "CLI" "" "OWN_EXECUTABLE;CLI_EXECUTABLE" ${ARGN})
  if(ARG_CLI AND NOT TARGET rigforge)
    return()
  endif()
  set(label ${layer})
  if(ARG_CLI)
    set(label cli)
  endif()
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  foreach(stem IN LISTS ARG_OWN_EXECUTABLE ARG_CLI_EXECUTABLE)
    set(source ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/${stem}_test.cpp)
    list(REMOVE_ITEM test_sources ${source})
    if(stem IN_LIST ARG_CLI_EXECUTABLE)
      if(TARGET rigforge)
        rigforge_add_test_executable(test_${layer}_${stem} ${layer} SOURCES ${source}
                                     LIBRARIES ${ARG_UNPARSED_ARGUMENTS} LABEL cli)
        target_compile_definitions(test_${layer}_${stem} PRIVATE RIGFORGE_CLI_EXE="$<TARGET_FILE:rigforge>")
        add_dependencies(test_${layer}_${stem} rigforge)
      endif()
    else()
      rigforge_add_test_executable(test_${layer}_${stem} ${layer} SOURCES ${source}
                                   LIBRARIES ${ARG_UNPARSED_ARGUMENTS} LABEL ${label})
    endif()
  endforeach()
  rigforge_add_test_executable(test_${layer} ${layer} SOURCES ${test_sources} LIBRARIES ${ARG_UNPARSED_ARGUMENTS}
                               LABEL ${label})
endfunction()

rigforge_add_tests(core rigforge::core)
rigforge_add_tests(kinematics rigforge::kinematics)
rigforge_add_tests(document rigforge::document)
rigforge_add_tests(io rigforge::io)
# The allocation tests replace the global allocation functions (operator new, malloc): each is its own program.
rigforge_add_tests(ik rigforge::ik rigforge::io OWN_EXECUTABLE fabrik_allocation jacobian_allocation multi_allocation)
rigforge_add_tests(armature rigforge::armature rigforge::io)
rigforge_add_tests(retarget rigforge::retarget rigforge::io)
rigforge_add_tests(rig rigforge::rig rigforge::io)
rigforge_add_tests(editor rigforge::editor rigforge::kinematics)
rigforge_add_tests(render rigforge::render rigforge::io)
rigforge_add_tests(eval rigforge::eval rigforge::io)
# The study runs draw contact sheets (Mesa), so their executable is named like the render tests.
rigforge_add_tests(study rigforge::study rigforge::io rigforge::rig rigforge::render CLI_EXECUTABLE run_render)
rigforge_add_tests(batch rigforge::batch rigforge::io rigforge::rig CLI_EXECUTABLE run)
# A real Slurm: the test starts a single-node cluster, submits batches as job arrays, cancels and resumes one
# (exit 77, skipped with its reason, where the daemons cannot run).
if(TARGET rigforge)
  add_test(NAME BatchSlurm.ArraysRunCancelAndResumeOnASingleNodeCluster
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch/slurm_cluster_test.sh $<TARGET_FILE:rigforge>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/BatchSlurm ${RIGFORGE_MODELS_DIR})
  set_tests_properties(BatchSlurm.ArraysRunCancelAndResumeOnASingleNodeCluster PROPERTIES LABELS cli
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
rigforge_add_tests(apps rigforge_cli OWN_EXECUTABLE render demo CLI)
# The editor end to end: each test runs rigforge-studio with a script on an Xvfb display of its own.
if(TARGET rigforge-studio)
  rigforge_add_tests(studio rigforge::io rigforge::render rigforge::armature)
  target_compile_definitions(test_studio PRIVATE RIGFORGE_STUDIO_EXE="$<TARGET_FILE:rigforge-studio>"
                                                 RIGFORGE_CLI_EXE="$<TARGET_FILE:rigforge>")
  add_dependencies(test_studio rigforge-studio rigforge)
endif()

# The Python module with pytest: one CTest test per tests/python/test_*.py, importing rigforge from the build
# tree (tests/python/conftest.py has the shared fixtures).
if(TARGET rigforge_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME Python.${stem} COMMAND ${RIGFORGE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(Python.${stem} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RIGFORGE_CLI=$<TARGET_FILE:rigforge>;RIGFORGE_MODELS_DIR=${RIGFORGE_MODELS_DIR};RIGFORGE_SOURCE_DIR=${PROJECT_SOURCE_DIR};RIGFORGE_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output/python")
  endforeach()
  # The documented install command puts a package that imports on its own.
  set(install_prefix ${CMAKE_BINARY_DIR}/test-output/python-install)
  add_test(NAME Python.install COMMAND bash -c
    "rm -rf '${install_prefix}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --component python --prefix '${install_prefix}' >/dev/null && cd / && PYTHONPATH='${install_prefix}/${RIGFORGE_PYTHON_INSTALL_DIR}' '${RIGFORGE_PYTHON_EXECUTABLE}' -c 'import rigforge; assert rigforge.__file__.startswith(\"${install_prefix}\"); rigforge.load(\"${RIGFORGE_MODELS_DIR}/BVH/01_03.bvh\")'")
  set_tests_properties(Python.install PROPERTIES LABELS python)
endif()

# The layers' includes follow the link graph of src/CMakeLists.txt (docs/ARCHITECTURE.md, "Checks").
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME LayerIncludes COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers.py
                                    ${PROJECT_SOURCE_DIR})
set_tests_properties(LayerIncludes PROPERTIES LABELS layers)
