// The PedSim social force model: desired force (relaxation to a desired velocity), Moussaïd
// social force between people (and the robot), obstacle force from walls; one Euler step.
#pragma once

#include <optional>
#include <span>

#include "proxnav/geometry/pose.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::simulation {

/// A moving disc as the social force sees it (a person or the robot).
struct ForceAgent {
  geometry::Vec2 position;             ///< [m]
  geometry::Vec2 velocity{0.0, 0.0};   ///< [m/s]
  double radius_m = 0.25;
};

/// (v0·e − v) / τ towards goal at desired speed v0 [m/s]; −v/τ (stop) without a goal. [m/s²]
geometry::Vec2 desired_force(const ForceAgent& self, const std::optional<geometry::Vec2>& goal,
                             double desired_speed_mps, const SocialForceParams& p);

/// Moussaïd et al. 2009 (as in PedSim): for each other agent j within the interaction range,
/// e = unit(x_j − x), t = unit(λ(v − v_j) + e), B = γ|λ(v − v_j) + e|, θ = angle(t → e) + εB,
/// f = −exp(−d/B − (n′Bθ)²)·t − sign(θ)·exp(−d/B − (nBθ)²)·t⊥. ε = 0.005 breaks head-on symmetry
/// (everyone sidesteps the same way). Unscaled: multiply by social_factor.
geometry::Vec2 social_force(const ForceAgent& self, std::span<const ForceAgent> others,
                            const SocialForceParams& p);

/// PedSim obstacle force from the closest wall point q: exp(−(|x − q| − r)/σ)·unit(x − q).
/// Unscaled: multiply by obstacle_factor.
geometry::Vec2 obstacle_force(const ForceAgent& self, std::span<const geometry::Segment> walls,
                              const SocialForceParams& p);

/// One Euler step of h [s]: a = f_desired·k_d + f_social·k_s + f_obstacle·k_o; v += h·a, capped at
/// the desired speed; x += h·v. A step that would cross a wall is cancelled (the person stops).
void social_force_step(ForceAgent& self, const std::optional<geometry::Vec2>& goal,
                       double desired_speed_mps, std::span<const ForceAgent> others,
                       std::span<const geometry::Segment> walls, const SocialForceParams& p,
                       double h_s);

}  // namespace proxnav::simulation
