// grow_blocked: the recovery margin around blocked cells, its keep discs and unknown cells.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/navigation/clearance_margin.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;
using geometry::Vec2;

/// Rows of the map as text, row y = 0 first: '#' 254, 'I' 253, '?' 255, '.' 0, else cost / 30.
std::vector<std::string> rows(const Costmap2D& m) {
  std::vector<std::string> out;
  for (int y = 0; y < m.size_y(); ++y) {
    std::string r;
    for (int x = 0; x < m.size_x(); ++x) {
      const auto c = m.cost(x, y);
      r += c == 254 ? '#' : c == 253 ? 'I' : c == 255 ? '?' : c == 0 ? '.' : static_cast<char>('0' + c / 30);
    }
    out.push_back(r);
  }
  return out;
}

CostModel unknown_allowed() {
  CostModel m;
  m.allow_unknown = true;
  return m;
}

Costmap2D seven_by_five() {
  Costmap2D m(7, 5, 0.1, 0.0, 0.0);
  m.set_cost(1, 2, costmap::kLethalObstacle);
  m.set_cost(2, 2, costmap::kInscribedInflatedObstacle);
  m.set_cost(5, 0, 200);  // graded cost: not blocked, kept unless near a blocked cell
  return m;
}

TEST(ClearanceMargin, OneCellGrowsTheBlockedRegionByItsEightNeighbours) {
  Costmap2D out;
  grow_blocked(seven_by_five(), 1, CostModel{}, {}, 0.0, out);
  EXPECT_EQ(rows(out), (std::vector<std::string>{
                           ".....6.",
                           "IIII...",
                           "I#II...",
                           "IIII...",
                           ".......",
                       }));
}

TEST(ClearanceMargin, TwoCellsAndTheOriginalBlockedCostsStay) {
  Costmap2D out;
  grow_blocked(seven_by_five(), 2, CostModel{}, {}, 0.0, out);
  EXPECT_EQ(rows(out), (std::vector<std::string>{
                           "IIIII6.",
                           "IIIII..",
                           "I#III..",  // x = 5 is 3 cells from (2, 2)
                           "IIIII..",
                           "IIIII..",
                       }));
}

TEST(ClearanceMargin, KeepDiscsAndZeroCells) {
  Costmap2D out;
  const Vec2 keep[] = {{0.05, 0.05}};  // the centre of cell (0, 0)
  grow_blocked(seven_by_five(), 1, CostModel{}, keep, 0.15, out);
  // (0, 1) and (1, 1) lie within 0.15 m of the keep point (0.1 and 0.141 m): unchanged.
  EXPECT_EQ(rows(out)[0], ".....6.");
  EXPECT_EQ(rows(out)[1], "..II...");
  grow_blocked(seven_by_five(), 0, CostModel{}, {}, 0.0, out);
  EXPECT_EQ(rows(out), rows(seven_by_five()));
}

TEST(ClearanceMargin, UnknownCellsBlockUnlessAllowed) {
  Costmap2D m(4, 1, 0.1, 0.0, 0.0);
  m.set_cost(0, 0, costmap::kNoInformation);
  Costmap2D out;
  grow_blocked(m, 1, CostModel{}, {}, 0.0, out);
  EXPECT_EQ(rows(out)[0], "?I..");
  grow_blocked(m, 1, unknown_allowed(), {}, 0.0, out);
  EXPECT_EQ(rows(out)[0], "?...");
}

}  // namespace
}  // namespace proxnav::navigation
