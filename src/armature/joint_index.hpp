#pragma once

#include <cstddef>

namespace rigforge::armature_detail {

// A joint or chain index (int, as the skeleton stores them) as a container subscript.
inline std::size_t at(int i) { return static_cast<std::size_t>(i); }

}  // namespace rigforge::armature_detail
