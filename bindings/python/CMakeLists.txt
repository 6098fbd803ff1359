# The Python module `rigforge`: the extension _rigforge (pybind11, from src/) and the pure-Python files of
# rigforge/, assembled as a package in <build>/python/rigforge, so that PYTHONPATH=<build>/python imports it
# from the build tree, and installed into the system Python's dist-packages by
# `cmake --install <build> --component python`.
# It is built for Debian's Python 3 (/usr/bin/python3), the interpreter Debian's Blender embeds.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
# The interpreter the module is for, which its tests run (tests/CMakeLists.txt).
set(RIGFORGE_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")

set(RIGFORGE_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/rigforge CACHE INTERNAL "")
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimization (a long link for little gain here) and no stripping.
pybind11_add_module(rigforge_python MODULE NO_EXTRAS ${sources})
set_target_properties(rigforge_python PROPERTIES OUTPUT_NAME _rigforge LIBRARY_OUTPUT_DIRECTORY
                                                 ${RIGFORGE_PYTHON_PACKAGE_DIR})
target_compile_definitions(rigforge_python PRIVATE RIGFORGE_VERSION="${PROJECT_VERSION}")
# The bindings are wrappers around library calls (built at -O2): -O1 compiles them in 20 % less time (bind_rig.cpp:
# 38 s at -O2, 31 s at -O1) without slowing what they call.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(rigforge_python PRIVATE -O1)
endif()
# The bindings are a unity build like the layers (batches of 8): pybind11's and Eigen's templates are then
# instantiated once per batch, not once per file (four bindings: 15 s together against 33 s apart). With that
# much of pybind11 in one file GCC 12 reports maybe-uninitialized members of Eigen's fixed-size vectors inside
# pybind11's type casters (Eigen/src/Core/PlainObjectBase.h, a false positive of its middle end), so that
# warning is off for the bindings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(rigforge_python PRIVATE -Wno-maybe-uninitialized)
endif()
target_link_libraries(rigforge_python PRIVATE rigforge::io rigforge::kinematics rigforge::ik rigforge::armature
                                              rigforge::retarget rigforge::rig rigforge::eval rigforge::render rigforge::study rigforge::batch
                                              rigforge_options)

# Type stubs (_rigforge.pyi) from the built module's signatures and docstrings; importing it here also fails the
# build when a binding cannot register.
add_custom_command(TARGET rigforge_python POST_BUILD
                   COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py ${RIGFORGE_PYTHON_PACKAGE_DIR}
                   COMMENT "Writing the Python module's type stubs" VERBATIM)

# The package's Python files, copied beside the extension (CMake copies them again when they change).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rigforge/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/rigforge/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/rigforge/py.typed)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${RIGFORGE_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

set(RIGFORGE_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install --component python` puts the package, relative to the prefix")
install(TARGETS rigforge_python LIBRARY DESTINATION ${RIGFORGE_PYTHON_INSTALL_DIR}/rigforge COMPONENT python)
install(FILES ${package_files} ${RIGFORGE_PYTHON_PACKAGE_DIR}/_rigforge.pyi DESTINATION ${RIGFORGE_PYTHON_INSTALL_DIR}/rigforge COMPONENT python)
