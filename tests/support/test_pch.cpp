// The translation unit that compiles the tests' shared precompiled header (see tests/CMakeLists.txt).
