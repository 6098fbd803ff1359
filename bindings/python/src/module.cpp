#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "errors.hpp"

PYBIND11_MODULE(_rigforge, module) {
  module.doc() =
      "RigForge's library: load and save characters and motion, forward kinematics and skinning, IK, "
      "skeleton "
      "matching, retargeting, auto-rigging, skin weights, metrics and rendering. Lengths are metres, +Y up, "
      "characters face +Z; rotations are unit quaternions stored x, y, z, w.";
  module.attr("__version__") = RIGFORGE_VERSION;
  rigforge::python::bindErrors(module);
  rigforge::python::bindCore(module);
  rigforge::python::bindBuilders(module);
  rigforge::python::bindIo(module);
  rigforge::python::bindKinematics(module);
  rigforge::python::bindIk(module);
  rigforge::python::bindArmature(module);
  rigforge::python::bindRetarget(module);
  rigforge::python::bindRig(module);
  rigforge::python::bindEval(module);
  rigforge::python::bindReferenceSkin(module);
  rigforge::python::bindRender(module);
  rigforge::python::bindStudy(module);
  rigforge::python::bindBatch(module);
}
