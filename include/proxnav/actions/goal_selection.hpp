// Goal selectors for the social actions: pure functions from (costmap, person pose, robot radius,
// parameters) to ranked candidate poses, each with the reason it was accepted or rejected.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::actions {

enum class Verdict {
  kAccepted,     ///< cheap, the robot fits, reachable (when a reachability check was given)
  kOffMap,       ///< the point is outside the costmap
  kOccupied,     ///< cost >= 253 at the centre (lethal or inscribed: the robot cannot stand there)
  kUnknown,      ///< cost 255
  kTooCostly,    ///< cost >= threshold
  kUnreachable,  ///< the reachability check (e.g. a global plan) failed
  /// Inside the served person's keep-out (SelectorParams::keep_out_radius) or another's
  /// (other_keep_outs): the motion guard would stop the robot before it got there, however cheap
  /// the cell (intimate_cost 252 draws no ring).
  kInKeepOut,
  kNotTried,     ///< a better-ranked candidate was accepted first
};

std::string to_string(Verdict v);

struct Candidate {
  std::string label;        ///< e.g. "front r_i+r_robot", "right 0.62", "behind 0.62"
  geometry::Pose2D pose;    ///< where the robot should stand, facing as the action needs
  std::uint8_t cost = 0;    ///< costmap value at the pose (0 when off map)
  Verdict verdict = Verdict::kNotTried;
  /// Accept when cost < this (the selector's threshold unless the candidate relaxes it).
  std::uint8_t cost_threshold = 20;
  /// Unit direction [world] in which an inscribed candidate may be moved (e.g. away from the
  /// person) by up to SelectorParams::max_nudge_m, so grid rounding of the intimate ring does not
  /// reject a point that lies exactly on its edge. Zero vector: never moved. Only a candidate
  /// whose cell is inscribed (253, the ring's cost) is moved, to the first point below 253 on
  /// the way; the walk gives up at a lethal (254: a wall, the intimate disc), unknown (255) or
  /// off-map point and never crosses a lethal cell, so a candidate in a wall stays occupied
  /// (until session 23 it was moved through a thin wall to its far side).
  geometry::Vec2 nudge_direction{0.0, 0.0};
  double nudged_by_m = 0.0;  ///< how far it was moved [m]
};

struct Selection {
  std::vector<Candidate> candidates;  ///< in the order tried
  std::optional<std::size_t> chosen;  ///< index into candidates
  /// True when no candidate was below its threshold and the cheapest standable one was taken
  /// (SelectorParams::accept_cheapest).
  bool relaxed = false;
  bool ok() const { return chosen.has_value(); }
  /// The chosen candidate; throws std::bad_optional_access when none was chosen (!ok()).
  const Candidate& best() const { return candidates.at(chosen.value()); }
  /// One-line summary, e.g. "no free candidate: front r_i: occupied (253); ...".
  std::string explain() const;
};

/// True when the robot can get from where it is to `goal` (e.g. a global plan exists).
using ReachabilityCheck = std::function<bool(const geometry::Pose2D& goal)>;

/// Largest SelectorParams::max_nudge_m [m]: the nudge compensates grid rounding (a cell or two),
/// it is no search. The mission YAML's `max_nudge` has the same bound.
inline constexpr double kMaxNudgeM = 1.0;
/// Most quarter-cell steps one nudge takes (1024 cells), whatever max_nudge_m and the resolution.
inline constexpr int kMaxNudgeSteps = 4096;

/// A disc the robot's centre may not stand in: the motion guard's keep-out around a person.
struct KeepOutDisc {
  geometry::Vec2 centre{0.0, 0.0};
  double radius = 0.0;  ///< [m]; 0 = no disc
};

/// True when `point` lies inside `disc`, more than 1 nm within its edge: a point on the edge
/// (r_i + r_robot, computed as the keep-out is) is one the guard lets the robot's centre reach.
bool inside(const KeepOutDisc& disc, const geometry::Vec2& point);

struct SelectorParams {
  double robot_radius = 0.22;     ///< [m], finite, >= 0
  double intimate_radius = 0.4;   ///< r_i [m], finite, >= 0
  std::uint8_t cost_threshold = 20;  ///< accept when cost < threshold (reference: 20), 1..255
  /// Largest outward move of a candidate whose cell is inscribed [m]; negative = one cell
  /// diagonal of the map (default), 0 = off; finite and at most kMaxNudgeM (until session 23
  /// +inf hung the selectors). The walk also ends after kMaxNudgeSteps steps.
  double max_nudge_m = -1.0;
  /// The robot's centre may not stand closer to the person's centre than this [m]: the motion
  /// guard's keep-out disc around her (the approach action takes it from
  /// PersonView::keep_out_radius_m; escort and follow, whose goals move with her, do not);
  /// 0 = no check. A lethal intimate zone (intimate_cost 254) already marks it on the costmap; with the
  /// reference's 252 the disc is passable and a candidate at r_i looks free, but the guard keeps
  /// the bodies apart, so the robot drove to a goal it could never reach ("stuck"). Finite, >= 0.
  double keep_out_radius = 0.0;
  /// The other people's keep-out discs: a goal beside the served person may lie on a bystander
  /// (under 252 nothing on the map marks her body). The approach action fills them; finite,
  /// radii >= 0.
  std::vector<KeepOutDisc> other_keep_outs;
  /// When no candidate is below its threshold, take the cheapest one the robot can stand on
  /// (cost < 253) and reach, instead of failing. Without cooperation zones (e.g. the concentric
  /// baseline) every frontal point carries personal-zone cost; the robot then stops where the
  /// cost is lowest, which is farther away.
  bool accept_cheapest = true;
};

/// "" when `p` is valid, else the reason, naming the parameter, its value and what is expected
/// ("SelectorParams: robot_radius must be a finite number >= 0 m, got -1"). The selectors call
/// it and throw std::invalid_argument with it; the mission YAML's bounds are the same.
std::string validate(const SelectorParams& p);

/// Every select_* throws std::invalid_argument before it looks at the map when its parameters
/// fail validate() or the person's pose is not finite ("select_approach_goal: person pose is not
/// finite: (nan, 0, 0)"). Until session 23 a NaN pose gave every candidate "off map", and
/// negative radii a candidate behind the person.
///
/// Approach: three points on the person's heading ray at r_i, r_i + r_robot, r_i + 2 r_robot,
/// the robot facing the person, tried nearest first (SPEC §4).
Selection select_approach_goal(const costmap::Costmap2D& map, const geometry::Pose2D& person,
                               const SelectorParams& p, const ReachabilityCheck& reachable = {});

/// Points in the person frame (x forward, y left) for escorting: right side first, then behind.
struct EscortParams : SelectorParams {
  std::vector<geometry::Vec2> side_points{{0.22, -0.62}, {0.22, -0.40}, {0.22, -0.84}};
  std::vector<geometry::Vec2> fallback_points{{-0.62, 0.0}};
  /// The fall-back behind lies in the escorting profile's rear lobe by design; it is accepted
  /// when the robot can stand there (cost below inscribed), not only when the cost is low.
  std::uint8_t fallback_cost_threshold = 253;
};

/// validate(SelectorParams) plus: at least one side point, every point finite,
/// fallback_cost_threshold 1..255 (as the mission YAML).
std::string validate(const EscortParams& p);

/// Escort: the right-side points (robot facing the person's heading), then the fall-back behind
/// for narrow passages such as doors. Candidate labels start with "side" or "behind".
Selection select_escort_goal(const costmap::Costmap2D& map, const geometry::Pose2D& person,
                             const EscortParams& p, const ReachabilityCheck& reachable = {});

struct FollowParams : SelectorParams {
  std::vector<double> behind_distances{0.62, 0.84, 0.40};  ///< [m] behind the person
};

/// validate(SelectorParams) plus: at least one distance, each finite and > 0 (as the mission YAML).
std::string validate(const FollowParams& p);

/// Follow: points behind the person on the heading ray, robot facing the person's heading.
Selection select_follow_goal(const costmap::Costmap2D& map, const geometry::Pose2D& person,
                             const FollowParams& p, const ReachabilityCheck& reachable = {});

/// Evaluates an ordered list of candidates (each with its own threshold): the first acceptable
/// one is chosen; the rest are marked kNotTried. A candidate the robot could stand on (cost
/// below 253, after the nudge) whose point lies inside one of `keep_outs` (more than 1 nm inside
/// its edge) is kInKeepOut, and accept_cheapest never takes it. Throws std::invalid_argument when
/// max_nudge_m is not finite or above kMaxNudgeM, a candidate's pose or nudge direction is not
/// finite, or a keep-out is not finite or its radius negative.
Selection evaluate_candidates(const costmap::Costmap2D& map, std::vector<Candidate> candidates,
                              double max_nudge_m, bool accept_cheapest,
                              const ReachabilityCheck& reachable, std::span<const KeepOutDisc> keep_outs = {});

}  // namespace proxnav::actions
