#include "proxnav/io/costmap_csv.hpp"

#include <cmath>

namespace proxnav::io {

CsvWriter costmap_csv(const costmap::Costmap2D& grid) {
  CsvWriter w({"mx", "my", "x_m", "y_m", "cost"});
  for (int my = 0; my < grid.size_y(); ++my) {
    for (int mx = 0; mx < grid.size_x(); ++mx) {
      // The centre to the nanometre: 0.075, not the 0.07500000000000001 the sum gives.
      const geometry::Vec2 c = grid.map_to_world(mx, my);
      const auto nm = [](double v) { return std::round(v * 1e9) / 1e9; };
      w.add_row(CsvRow().add(mx).add(my).add(nm(c.x())).add(nm(c.y())).add(static_cast<int>(grid.cost(mx, my))));
    }
  }
  return w;
}

}  // namespace proxnav::io
