# One static library per layer; dependencies point downwards only (see docs/ARCHITECTURE.md).
rigforge_add_layer(core PUBLIC_DEPS Eigen3::Eigen)
rigforge_add_layer(kinematics PUBLIC_DEPS rigforge::core)
rigforge_add_layer(io PUBLIC_DEPS rigforge::core rigforge::kinematics nlohmann_json::nlohmann_json
                   PRIVATE_DEPS TinyGLTF::TinyGLTF assimp::assimp stb)
rigforge_add_layer(ik PUBLIC_DEPS rigforge::core rigforge::kinematics PRIVATE_DEPS rigforge::io)
rigforge_add_layer(armature PUBLIC_DEPS rigforge::core rigforge::kinematics PRIVATE_DEPS rigforge::io)
include(EmbedFiles)
rigforge_embed_files(rigforge_armature NAME profiles GLOB ${PROJECT_SOURCE_DIR}/data/profiles/*.json)
rigforge_add_layer(retarget PUBLIC_DEPS rigforge::core rigforge::kinematics rigforge::ik rigforge::armature
                   PRIVATE_DEPS rigforge::io Threads::Threads)
rigforge_add_layer(rig PUBLIC_DEPS rigforge::core rigforge::kinematics
                   PRIVATE_DEPS rigforge::io meshoptimizer::meshoptimizer Threads::Threads)
rigforge_add_layer(render PUBLIC_DEPS rigforge::core rigforge::kinematics
                   PRIVATE_DEPS rigforge::io OpenGL::OpenGL OpenGL::EGL stb)
# The peers the comparisons measure against (orocos KDL) are private to the eval layer.
add_library(orocos_kdl_peer INTERFACE)
target_include_directories(orocos_kdl_peer SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(orocos_kdl_peer INTERFACE ${orocos_kdl_LIBRARIES})
rigforge_add_layer(eval PUBLIC_DEPS rigforge::core rigforge::kinematics rigforge::ik rigforge::armature
                   rigforge::retarget rigforge::rig
                   PRIVATE_DEPS rigforge::io orocos_kdl_peer)
rigforge_embed_files(rigforge_eval NAME evalProfiles GLOB ${PROJECT_SOURCE_DIR}/data/profiles/eval/*.json)
