// ActivityProfile: the proxemic zone parameters of one human activity (cooking, running, ...).
// Asymmetric Gaussian widths in metres, up to kMaxCooperationZones cooperation sectors, extent clip.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace proxnav::proxemics {

/// An angular sector relative to the person's heading where the robot may come close (r_i < r <
/// personal radius gets no proxemic cost). direction 0 = in front, pi = behind, +pi/2 = left.
struct CooperationZone {
  double direction = 0.0;  ///< [rad], relative to the heading
  double width = 0.0;      ///< full opening angle [rad], (0, 2*pi]
  bool operator==(const CooperationZone&) const = default;
};

inline constexpr std::size_t kMaxCooperationZones = 4;

/// Parameters of one activity's zone. sigma_* are the Gaussian standard deviations [m]
/// (NOT the reference's var_*: sigma = var / 2, see io/nav2_params.hpp).
struct ActivityProfile {
  std::string name;
  double sigma_front = 0.45;  ///< along the heading, in front [m]
  double sigma_side = 0.45;   ///< sideways [m]
  double sigma_rear = 0.6;    ///< behind [m]
  std::vector<CooperationZone> cooperation_zones;
  std::optional<double> max_radius;  ///< zone clipped at this distance [m]; none = cut-off only
  bool heading_known = true;  ///< false: always circular with the largest sigma (e.g. bathroom)
  bool operator==(const ActivityProfile&) const = default;
};

/// Reason the profile is invalid, or empty when it is fine (sigmas > 0 and finite, at most
/// kMaxCooperationZones zones with width in (0, 2*pi], max_radius > 0).
std::string validate(const ActivityProfile& p);

}  // namespace proxnav::proxemics
