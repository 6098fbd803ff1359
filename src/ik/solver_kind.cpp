#include "rigforge/ik/solver_kind.hpp"

#include <array>

namespace rigforge {
namespace {

struct KindName {
  SolverKind kind;
  const char* name;
};

constexpr std::array<KindName, 9> kKindNames{{
    {SolverKind::kJacobianTranspose, "jacobian-transpose"},
    {SolverKind::kPseudoInverse, "pseudo-inverse"},
    {SolverKind::kDampedLeastSquares, "dls"},
    {SolverKind::kSelectivelyDamped, "sdls"},
    {SolverKind::kCcdBackward, "ccd-backward"},
    {SolverKind::kCcdForward, "ccd-forward"},
    {SolverKind::kFabrik, "fabrik"},
    {SolverKind::kTwoBone, "two-bone"},
    {SolverKind::kHybrid, "hybrid"},
}};

constexpr std::array<SolverKind, 9> kAllKinds{SolverKind::kJacobianTranspose,
                                              SolverKind::kPseudoInverse,
                                              SolverKind::kDampedLeastSquares,
                                              SolverKind::kSelectivelyDamped,
                                              SolverKind::kCcdBackward,
                                              SolverKind::kCcdForward,
                                              SolverKind::kFabrik,
                                              SolverKind::kTwoBone,
                                              SolverKind::kHybrid};

}  // namespace

const char* toString(SolverKind kind) {
  for (const KindName& entry : kKindNames) {
    if (entry.kind == kind) return entry.name;
  }
  return "unknown";
}

std::optional<SolverKind> parseSolverKind(std::string_view name) {
  if (name == "ccd") return SolverKind::kCcdBackward;
  for (const KindName& entry : kKindNames) {
    if (entry.name == name) return entry.kind;
  }
  return std::nullopt;
}

std::span<const SolverKind> allSolverKinds() { return kAllKinds; }

}  // namespace rigforge
