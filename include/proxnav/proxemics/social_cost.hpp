// social_cost_at: the cost the social layer gives one exact point, without a grid.
// The "ruler" of the metrics uses it, so Ψ reads the robot centre itself at O(people) per tick.
#pragma once

#include <cstdint>
#include <vector>

#include "proxnav/costmap/observations.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"
#include "proxnav/proxemics/social_layer.hpp"

namespace proxnav::proxemics {

/// The social layer's rules (intimate disc, inscribed ring, max_radius clip, cooperation
/// sectors, cut-off, front/rear asymmetric Gaussian, max over people) evaluated at (x, y) [m].
/// Under params.line_of_sight a person whose line to (x, y) crosses a lethal cell of
/// `occluders` adds nothing (no occluders: nothing is hidden).
/// At a cell centre it equals the value SocialLayer draws into that cell (given the same
/// occluders).
std::uint8_t social_cost_at(double x, double y, const std::vector<costmap::TrackedPerson>& people,
                            const ProfileCatalog& catalog, const SocialLayer::Params& params,
                            const costmap::Costmap2D* occluders = nullptr);

}  // namespace proxnav::proxemics
