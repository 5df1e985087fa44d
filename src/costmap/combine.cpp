#include "proxnav/costmap/combine.hpp"

#include <algorithm>

namespace proxnav::costmap {

void combine(Costmap2D& master, const Costmap2D& layer, const CellWindow& w, CombineMode mode) {
  auto& m = master.data();
  const auto& l = layer.data();
  for (int y = w.min_y; y < w.max_y; ++y) {
    const std::size_t row = master.index(0, y);
    for (int x = w.min_x; x < w.max_x; ++x) {
      const std::size_t i = row + x;
      const std::uint8_t lv = l[i];
      std::uint8_t& mv = m[i];
      switch (mode) {
        case CombineMode::kTrueOverwrite:
          mv = lv;
          break;
        case CombineMode::kOverwrite:
          if (lv != kNoInformation) mv = lv;
          break;
        case CombineMode::kMax:
          if (lv == kNoInformation) break;
          if (mv == kNoInformation || mv < lv) mv = lv;
          break;
        case CombineMode::kMaxWithoutUnknownOverwrite:
          if (lv == kNoInformation || mv == kNoInformation) break;
          if (mv < lv) mv = lv;
          break;
        case CombineMode::kAddition:
          // Nav2 updateWithAddition: unknown master takes the layer value; otherwise the sum,
          // capped just below inscribed (so addition never creates an obstacle).
          if (lv == kNoInformation) break;
          if (mv == kNoInformation) {
            mv = lv;
          } else {
            mv = static_cast<std::uint8_t>(std::min<int>(mv + lv, kMaxNonObstacle));
          }
          break;
      }
    }
  }
}

std::optional<CombineMode> combine_mode_from_string(std::string_view s) {
  if (s == "overwrite") return CombineMode::kOverwrite;
  if (s == "true_overwrite") return CombineMode::kTrueOverwrite;
  if (s == "max") return CombineMode::kMax;
  if (s == "max_without_unknown_overwrite") return CombineMode::kMaxWithoutUnknownOverwrite;
  if (s == "addition") return CombineMode::kAddition;
  return std::nullopt;
}

std::string to_string(CombineMode m) {
  switch (m) {
    case CombineMode::kOverwrite: return "overwrite";
    case CombineMode::kTrueOverwrite: return "true_overwrite";
    case CombineMode::kMax: return "max";
    case CombineMode::kMaxWithoutUnknownOverwrite: return "max_without_unknown_overwrite";
    case CombineMode::kAddition: return "addition";
  }
  return "max";
}

}  // namespace proxnav::costmap
