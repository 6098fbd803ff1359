#pragma once

#include <pybind11/pybind11.h>

namespace rigforge::python {

// One function per part of the library, each adding its classes and functions to the module `_rigforge`
// (module.cpp calls them in this order: later parts use the types of earlier ones).
void bindCore(pybind11::module_& module);        // Transform, Skeleton, Pose, meshes, skins, clips, Character
void bindBuilders(pybind11::module_& module);    // characters and clips made from numpy arrays
void bindIo(pybind11::module_& module);          // load, save, import options
void bindKinematics(pybind11::module_& module);  // forward kinematics, skinning, clip sampling
void bindIk(pybind11::module_& module);          // chains, targets, solvers, armatures
void bindArmature(pybind11::module_& module);    // analysis, skeleton matching, chain maps
void bindRetarget(pybind11::module_& module);    // retarget options, retarget, its record
void bindRig(pybind11::module_& module);         // rig, weights, their options and reports
void bindEval(pybind11::module_& module);        // retarget, rig and IK metrics
void bindReferenceSkin(pybind11::module_& module);  // skin weights against a file's own skin
void bindRender(pybind11::module_& module);         // images, contact sheets, Character._repr_png_
void bindStudy(pybind11::module_& module);          // study files, study runs and their results
void bindBatch(pybind11::module_& module);          // batch manifests, runs and their status

}  // namespace rigforge::python
