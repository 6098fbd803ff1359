# RigForge Studio, the interactive editor: GLFW for the window, Debian's Dear ImGui (its static library holds
# the GLFW and OpenGL 3 backends) for the panels, the render layer for the viewport. One file per panel; the
# editor layer holds every state change, so this app only draws the document and turns input into commands.
find_package(glfw3 3.3 REQUIRED)
find_library(IMGUI_LIBRARY NAMES imgui REQUIRED)
find_path(IMGUI_INCLUDE_DIR NAMES imgui.h PATH_SUFFIXES imgui REQUIRED)
add_library(dear_imgui INTERFACE)
target_include_directories(dear_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(dear_imgui INTERFACE ${IMGUI_LIBRARY} glfw OpenGL::OpenGL ${CMAKE_DL_LIBS})

file(GLOB studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rigforge-studio ${studio_sources})
# GLFW's header declares OpenGL 3.3 core with prototypes, resolved by GLVND's libOpenGL as in the render layer.
target_compile_definitions(rigforge-studio PRIVATE GLFW_INCLUDE_GLCOREARB GL_GLEXT_PROTOTYPES)
target_link_libraries(rigforge-studio PRIVATE rigforge::editor rigforge::render rigforge::io rigforge::document
                                              dear_imgui CLI11::CLI11 nlohmann_json::nlohmann_json rigforge_options)
