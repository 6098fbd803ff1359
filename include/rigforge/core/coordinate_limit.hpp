#pragma once

namespace rigforge {

// The largest coordinate magnitude readers and Character::validate accept, in the file's units (1e15 m is
// a hundred light-days): no character or motion comes near it, and squared lengths and cross products of
// such numbers stay far below float's limit of 3.4e38.
inline constexpr float kMaxCoordinate = 1e15f;

}  // namespace rigforge
