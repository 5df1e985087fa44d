// World::add_wall: static geometry that appears during a run (a door closing).
#include <cmath>

#include "proxnav/simulation/world.hpp"

namespace proxnav::simulation {

bool World::add_wall(const geometry::Segment& wall) {
  if (!wall.a.allFinite() || !wall.b.allFinite() || (wall.a - wall.b).norm() < 1e-9) return false;
  spec_.walls.push_back(wall);
  return true;
}

}  // namespace proxnav::simulation
