# One static library per layer; dependencies point downwards only (see docs/ARCHITECTURE.md).
rigforge_add_layer(core PUBLIC_DEPS Eigen3::Eigen)
rigforge_add_layer(kinematics PUBLIC_DEPS rigforge::core)
# The small base of every layer that keeps a file of its own: versioned JSON documents and atomic writes.
rigforge_add_layer(document PUBLIC_DEPS rigforge::core nlohmann_json::nlohmann_json)
rigforge_add_layer(io PUBLIC_DEPS rigforge::core rigforge::document
                   PRIVATE_DEPS rigforge::kinematics TinyGLTF::TinyGLTF assimp::assimp stb)
rigforge_add_layer(ik PUBLIC_DEPS rigforge::core rigforge::kinematics PRIVATE_DEPS rigforge::document)
# The solvers' inner loops are Eigen quaternion and small-vector code that GCC 12 inlines only at -O3 (1.1-1.3x
# per solve, docs/PERFORMANCE.md "IK"); the rest of the build keeps -O2 (the same flag on the core,
# kinematics and retarget layers left the retargeter's frames per second unchanged).
target_compile_options(rigforge_ik PRIVATE $<$<CONFIG:Release>:-O3>)
rigforge_add_layer(armature PUBLIC_DEPS rigforge::core rigforge::kinematics PRIVATE_DEPS rigforge::document)
include(EmbedFiles)
rigforge_embed_files(rigforge_armature NAME profiles GLOB ${PROJECT_SOURCE_DIR}/data/profiles/*.json)
rigforge_add_layer(retarget PUBLIC_DEPS rigforge::core rigforge::kinematics rigforge::ik rigforge::armature
                   nlohmann_json::nlohmann_json PRIVATE_DEPS rigforge::document Threads::Threads)
rigforge_add_layer(rig PUBLIC_DEPS rigforge::core rigforge::kinematics nlohmann_json::nlohmann_json
                   PRIVATE_DEPS rigforge::document meshoptimizer::meshoptimizer Threads::Threads)
rigforge_add_layer(render PUBLIC_DEPS rigforge::core rigforge::kinematics
                   PRIVATE_DEPS rigforge::document OpenGL::OpenGL OpenGL::EGL stb)
# The peers the comparisons measure against (orocos KDL) are private to the eval layer.
add_library(orocos_kdl_peer INTERFACE)
target_include_directories(orocos_kdl_peer SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(orocos_kdl_peer INTERFACE ${orocos_kdl_LIBRARIES})
rigforge_add_layer(eval PUBLIC_DEPS rigforge::core rigforge::kinematics rigforge::ik rigforge::armature
                   rigforge::retarget rigforge::rig
                   PRIVATE_DEPS rigforge::io orocos_kdl_peer)
rigforge_embed_files(rigforge_eval NAME evalProfiles GLOB ${PROJECT_SOURCE_DIR}/data/profiles/eval/*.json)
# Studies: cells of inputs × methods run in parallel with a cache, measured with the eval layer's metrics, and the
# report folder (index.html with Vega-Lite charts, results.csv, results.json) with contact sheets from render.
rigforge_add_layer(study PUBLIC_DEPS rigforge::core rigforge::eval
                   PRIVATE_DEPS rigforge::io rigforge::render rigforge::document rigforge::retarget rigforge::rig
                   Threads::Threads)
target_compile_definitions(rigforge_study PRIVATE RIGFORGE_VERSION="${PROJECT_VERSION}")
rigforge_embed_files(rigforge_study NAME studyReportAssets GLOB ${PROJECT_SOURCE_DIR}/data/study-report/*)
target_compile_definitions(rigforge_study PRIVATE
                           RIGFORGE_REPORT_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/build/tools/node_modules")
# Batches: manifests of rig, retarget and convert jobs run on a thread pool with resume, shards and Slurm job
# arrays (the file-to-file jobs the verbs run one at a time live here too).
rigforge_add_layer(batch PUBLIC_DEPS rigforge::core rigforge::kinematics rigforge::io rigforge::retarget rigforge::rig
                   rigforge::eval nlohmann_json::nlohmann_json
                   PRIVATE_DEPS rigforge::document rigforge::armature Threads::Threads)
target_compile_definitions(rigforge_batch PRIVATE RIGFORGE_VERSION="${PROJECT_VERSION}")
# The editor's document, commands, file actions, viewport scene, background jobs and mathematics, without
# window code (the studio app draws it).
rigforge_add_layer(editor PUBLIC_DEPS rigforge::core rigforge::io rigforge::render rigforge::eval
                   PRIVATE_DEPS rigforge::kinematics rigforge::document Threads::Threads)
