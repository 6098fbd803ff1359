add_subdirectory(rigforge)
