# The bindings: the Python module `rigforge` and the Blender add-on that uses it.
add_subdirectory(python)
add_subdirectory(blender)
