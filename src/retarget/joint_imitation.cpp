#include "joint_imitation.hpp"

namespace rigforge {

void ImitationJob::run() const {
  const Quat inverseAlignment = alignment.conjugate();
  for (size_t j = 0; j < sourceModel.size(); ++j)
    sourceDelta[j] =
        (alignment * sourceModel[j] * sourceRestModel[j].conjugate() * inverseAlignment).normalized();
  for (size_t k = 0; k < targetParents.size(); ++k) {
    const int parent = targetParents[k];
    const Quat parentModel =
        parent == kNoParent ? Quat::Identity() : targetModel[static_cast<size_t>(parent)];
    const JointCorrespondence& correspondence = correspondences[k];
    if (static_cast<int>(k) == targetRoot && sourceRoot >= 0) {
      targetModel[k] = (sourceDelta[static_cast<size_t>(sourceRoot)] * targetRestModel[k]).normalized();
    } else if (correspondence.source.valid()) {
      const JointSample& sample = correspondence.source;
      const Quat delta = sample.t == 0.0f
                             ? sourceDelta[static_cast<size_t>(sample.a)]
                             : slerpShortest(sourceDelta[static_cast<size_t>(sample.a)],
                                             sourceDelta[static_cast<size_t>(sample.b)], sample.t);
      targetModel[k] = (delta * correspondence.restCorrection * targetRestModel[k]).normalized();
    } else {
      targetModel[k] = (parentModel * targetRest[k].rotation).normalized();
      targetLocal[k].rotation = targetRest[k].rotation;
      continue;
    }
    targetLocal[k].rotation = (parentModel.conjugate() * targetModel[k]).normalized();
  }
}

}  // namespace rigforge
