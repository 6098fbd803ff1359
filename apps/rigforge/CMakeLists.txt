# The `rigforge` command-line tool: main.cpp dispatches to one file per verb.
file(GLOB verb_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM verb_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rigforge_cli STATIC ${verb_sources})
target_include_directories(rigforge_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rigforge_cli PUBLIC rigforge::io rigforge::kinematics rigforge::ik rigforge::armature rigforge::retarget
                                   rigforge::rig rigforge::render rigforge::eval rigforge::study rigforge::batch CLI11::CLI11 nlohmann_json::nlohmann_json
                                   PRIVATE rigforge_options)
add_executable(rigforge main.cpp)
target_link_libraries(rigforge PRIVATE rigforge_cli rigforge_options)
