// Nav2 cost values, as users of Nav2 know them.
// 0 free, 1..252 graded, 253 inscribed (robot centre here = collision), 254 lethal, 255 unknown.
#pragma once

#include <cstdint>

namespace proxnav::costmap {

inline constexpr std::uint8_t kFreeSpace = 0;
inline constexpr std::uint8_t kMaxNonObstacle = 252;
inline constexpr std::uint8_t kInscribedInflatedObstacle = 253;
inline constexpr std::uint8_t kLethalObstacle = 254;
inline constexpr std::uint8_t kNoInformation = 255;

}  // namespace proxnav::costmap
