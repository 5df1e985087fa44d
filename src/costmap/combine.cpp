#include "proxnav/costmap/combine.hpp"

#include <algorithm>
#include <stdexcept>

#include "number_text.hpp"

namespace proxnav::costmap {

namespace {
// "100 x 100 cells at 0.05 m/cell, origin (0, 0) m"
std::string geometry_text(const Costmap2D& g) {
  return std::to_string(g.size_x()) + " x " + std::to_string(g.size_y()) + " cells at " +
         detail::number_text(g.resolution()) + " m/cell, origin (" + detail::number_text(g.origin_x()) +
         ", " + detail::number_text(g.origin_y()) + ") m";
}

// The mode is chosen once per call; the per-cell rule (new master value from the master's and the
// layer's) is inlined into each row loop, which stores unconditionally so it vectorises.
template <class Rule>
void for_each_cell(Costmap2D& master, const Costmap2D& layer, const CellWindow& w, Rule rule) {
  auto* m = master.data().data();
  const auto* l = layer.data().data();
  // Bounds in locals: a store through uint8_t* may alias `w`, which would stop vectorisation.
  const int x0 = w.min_x, x1 = w.max_x, y0 = w.min_y, y1 = w.max_y;
  const std::size_t nx = static_cast<std::size_t>(master.size_x());
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* mr = m + nx * static_cast<std::size_t>(y);
    const std::uint8_t* lr = l + nx * static_cast<std::size_t>(y);
    for (int x = x0; x < x1; ++x) mr[x] = rule(mr[x], lr[x]);
  }
}
}  // namespace

void combine(Costmap2D& master, const Costmap2D& layer, const CellWindow& window, CombineMode mode) {
  // Once per call: the row loops below index both grids with the master's layout.
  if (!master.same_geometry(layer)) {
    throw std::invalid_argument("combine: the layer is " + geometry_text(layer) + ", the master " +
                                geometry_text(master) + " (the same geometry is required)");
  }
  const CellWindow w = master.clip(window);
  switch (mode) {
    case CombineMode::kTrueOverwrite:
      for (int y = w.min_y; y < w.max_y; ++y) {
        const std::size_t row = master.index(0, y);
        std::copy(layer.data().begin() + static_cast<long>(row + w.min_x),
                  layer.data().begin() + static_cast<long>(row + w.max_x),
                  master.data().begin() + static_cast<long>(row + w.min_x));
      }
      break;
    case CombineMode::kOverwrite:
      for_each_cell(master, layer, w, [](std::uint8_t mv, std::uint8_t lv) {
        return lv != kNoInformation ? lv : mv;
      });
      break;
    case CombineMode::kMax:
      for_each_cell(master, layer, w, [](std::uint8_t mv, std::uint8_t lv) {
        return lv != kNoInformation && (mv == kNoInformation || mv < lv) ? lv : mv;
      });
      break;
    case CombineMode::kMaxWithoutUnknownOverwrite:
      for_each_cell(master, layer, w, [](std::uint8_t mv, std::uint8_t lv) {
        return lv != kNoInformation && mv != kNoInformation && mv < lv ? lv : mv;
      });
      break;
    case CombineMode::kAddition:
      // Nav2 updateWithAddition: unknown master takes the layer value; otherwise the sum,
      // capped just below inscribed (so addition never creates an obstacle).
      for_each_cell(master, layer, w, [](std::uint8_t mv, std::uint8_t lv) {
        if (lv == kNoInformation) return mv;
        return mv == kNoInformation ? lv
                                    : static_cast<std::uint8_t>(std::min<int>(mv + lv, kMaxNonObstacle));
      });
      break;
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
