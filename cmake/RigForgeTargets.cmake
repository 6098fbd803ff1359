# Helpers that give every RigForge target the same warnings, sanitizers and layout.

# Warning and sanitizer flags shared by every target of the project.
add_library(rigforge_options INTERFACE)
target_compile_options(rigforge_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports false -Wrestrict overlaps inside libstdc++'s std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(rigforge_options INTERFACE -Wno-restrict)
endif()
if(RIGFORGE_WERROR)
  target_compile_options(rigforge_options INTERFACE -Werror)
endif()
if(RIGFORGE_SANITIZE)
  target_compile_options(rigforge_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(rigforge_options INTERFACE -fsanitize=address,undefined)
endif()

# rigforge_add_layer(NAME PUBLIC_DEPS <targets...> PRIVATE_DEPS <targets...>) builds src/NAME/*.cpp into the
# library rigforge_NAME (alias rigforge::NAME). Public headers are included as "rigforge/NAME/file.hpp". A
# layer whose sources are not written yet is a header-only interface library, so the graph stays complete.
function(rigforge_add_layer name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    add_library(rigforge_${name} INTERFACE)
    add_library(rigforge::${name} ALIAS rigforge_${name})
    target_include_directories(rigforge_${name} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(rigforge_${name} INTERFACE ${ARG_PUBLIC_DEPS})
    return()
  endif()
  add_library(rigforge_${name} STATIC ${sources})
  add_library(rigforge::${name} ALIAS rigforge_${name})
  # The Python module links the layers into a shared object; executables keep their own (PIE) code.
  if(RIGFORGE_BUILD_PYTHON)
    set_target_properties(rigforge_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  target_include_directories(rigforge_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(rigforge_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE rigforge_options ${ARG_PRIVATE_DEPS})
endfunction()

# Fuzz builds instrument every library for AddressSanitizer and, with RIGFORGE_FUZZ_COVERAGE, for libFuzzer's
# coverage guidance (a fifth of the build's compile time: CI's short smoke runs go without it); the fuzz
# executables add the libFuzzer driver (fuzz/CMakeLists.txt).
if(RIGFORGE_BUILD_FUZZ)
  target_compile_options(rigforge_options INTERFACE -fsanitize=address -fno-omit-frame-pointer)
  target_link_options(rigforge_options INTERFACE -fsanitize=address)
  if(RIGFORGE_FUZZ_COVERAGE)
    target_compile_options(rigforge_options INTERFACE -fsanitize=fuzzer-no-link)
  endif()
endif()
