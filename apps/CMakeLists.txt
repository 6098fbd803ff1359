add_subdirectory(rigforge)
if(RIGFORGE_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
