# One static library per layer; dependencies point downwards only (see docs/ARCHITECTURE.md).
rigforge_add_layer(core PUBLIC_DEPS Eigen3::Eigen)
rigforge_add_layer(kinematics PUBLIC_DEPS rigforge::core)
rigforge_add_layer(io PUBLIC_DEPS rigforge::core rigforge::kinematics nlohmann_json::nlohmann_json
                   PRIVATE_DEPS TinyGLTF::TinyGLTF assimp::assimp stb)
rigforge_add_layer(ik PUBLIC_DEPS rigforge::core rigforge::kinematics PRIVATE_DEPS rigforge::io)
rigforge_add_layer(armature PUBLIC_DEPS rigforge::core rigforge::kinematics PRIVATE_DEPS rigforge::io)
rigforge_add_layer(rig PUBLIC_DEPS rigforge::core rigforge::kinematics
                   PRIVATE_DEPS rigforge::io meshoptimizer::meshoptimizer Threads::Threads)
rigforge_add_layer(render PUBLIC_DEPS rigforge::core rigforge::kinematics
                   PRIVATE_DEPS rigforge::io OpenGL::OpenGL OpenGL::EGL stb)
