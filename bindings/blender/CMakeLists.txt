# The Blender add-on rigforge_blender: <build>/rigforge_blender.zip, installed from Blender's Edit → Preferences →
# Add-ons → Install. The zip is self-contained: beside the add-on's Python files it carries a copy of the module
# rigforge (the extension, __init__.py, the stubs) in rigforge_blender/vendor/rigforge, which the add-on imports
# when Blender's Python has no rigforge of its own (bindings/blender/rigforge_blender/module.py).
set(staging ${CMAKE_CURRENT_BINARY_DIR}/staging)
set(RIGFORGE_BLENDER_ZIP ${CMAKE_BINARY_DIR}/rigforge_blender.zip CACHE INTERNAL "")
file(GLOB addon_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rigforge_blender/*.py)
file(GLOB module_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bindings/python/rigforge/*.py
     ${PROJECT_SOURCE_DIR}/bindings/python/rigforge/py.typed)
set(vendor ${staging}/rigforge_blender/vendor)
add_custom_command(
  OUTPUT ${RIGFORGE_BLENDER_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${staging}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${vendor}/rigforge
  COMMAND ${CMAKE_COMMAND} -E copy ${addon_files} ${staging}/rigforge_blender/
  COMMAND ${CMAKE_COMMAND} -E touch ${vendor}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:rigforge_python> ${RIGFORGE_PYTHON_PACKAGE_DIR}/_rigforge.pyi
          ${module_files} ${vendor}/rigforge/
  COMMAND ${CMAKE_COMMAND} -E rm -f ${RIGFORGE_BLENDER_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${staging} ${CMAKE_COMMAND} -E tar cf ${RIGFORGE_BLENDER_ZIP} --format=zip
          rigforge_blender
  DEPENDS ${addon_files} ${module_files} rigforge_python
  COMMENT "Packing the Blender add-on ${RIGFORGE_BLENDER_ZIP}"
  VERBATIM)
add_custom_target(rigforge_blender_zip ALL DEPENDS ${RIGFORGE_BLENDER_ZIP})
add_dependencies(rigforge_blender_zip rigforge_python)
# `cmake --install <build> --component blender` puts the zip in <prefix>/share/rigforge.
install(FILES ${RIGFORGE_BLENDER_ZIP} DESTINATION share/rigforge COMPONENT blender)

# Headless tests with Debian's Blender: each script installs the add-on from the zip into a user folder of
# its own, runs an operator on the test models and checks the result against the module's for the same input.
if(RIGFORGE_BUILD_TESTS)
  find_program(BLENDER blender)
  if(BLENDER)
    if(DEFINED RIGFORGE_MODELS_DIR)
      set(models ${RIGFORGE_MODELS_DIR})
    else()
      set(models /usr/share/assimp/models)
    endif()
    set(RIGFORGE_BLENDER_TEST_ARGS ${RIGFORGE_BLENDER_ZIP} ${models} ${CMAKE_BINARY_DIR}/test-output/blender
        CACHE INTERNAL "")
    file(GLOB scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/blender/test_addon_*.py)
    foreach(script IN LISTS scripts)
      get_filename_component(stem ${script} NAME_WE)
      string(REPLACE "test_addon_" "" what ${stem})
      set(home ${CMAKE_BINARY_DIR}/test-output/blender/${what})
      # No PYTHONPATH: the add-on imports the rigforge copy inside the zip, as a user's Blender would.
      add_test(NAME Blender.addon_${what}
               COMMAND ${BLENDER} -b --factory-startup --python-exit-code 1 --python ${script} --
                       ${RIGFORGE_BLENDER_TEST_ARGS})
      set_tests_properties(Blender.addon_${what} PROPERTIES LABELS blender TIMEOUT 120 ENVIRONMENT
        "BLENDER_USER_SCRIPTS=${home}/scripts;BLENDER_USER_CONFIG=${home}/config;PYTHONPATH=;PYTHONNOUSERSITE=1")
    endforeach()
  endif()
endif()
