// The five Nav2 ways a layer's own grid is combined into the master grid inside a window.
// overwrite, true overwrite, max, max without unknown overwrite, addition (clamped at 252).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "proxnav/costmap/costmap_2d.hpp"

namespace proxnav::costmap {

enum class CombineMode {
  kOverwrite,                   ///< layer value replaces master, except where layer is 255
  kTrueOverwrite,               ///< layer value replaces master, unknown included
  kMax,                         ///< max(master, layer); skip layer 255; master 255 is overwritten
  kMaxWithoutUnknownOverwrite,  ///< like kMax, but a master 255 stays 255
  kAddition,                    ///< master + layer capped at 252 (Nav2); skip layer 255
};

/// Combines `layer` into `master` over `window`, clipped to the grid (master.clip(window)).
/// Throws std::invalid_argument naming both geometries when `layer` does not have `master`'s
/// size, resolution and origin (same_geometry).
void combine(Costmap2D& master, const Costmap2D& layer, const CellWindow& window, CombineMode mode);

/// Parses "overwrite", "true_overwrite", "max", "max_without_unknown_overwrite", "addition".
std::optional<CombineMode> combine_mode_from_string(std::string_view s);
std::string to_string(CombineMode m);

}  // namespace proxnav::costmap
