// PedestrianModel: how one simulated person moves (standing, rotating, route walking with the
// social force, scripted), behind one small interface so the World steps them all alike.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "proxnav/geometry/pose.hpp"
#include "proxnav/simulation/social_force.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::simulation {

/// The moving part of a person's state.
struct PedestrianMotion {
  geometry::Pose2D pose;                  ///< [m, rad]
  geometry::Vec2 velocity{0.0, 0.0};      ///< [m/s]
  double radius_m = 0.25;
};

/// What a person sees while stepping: walls and the other agents (people and the robot), all as
/// they were at the start of the step (synchronous update).
struct PedestrianContext {
  std::span<const geometry::Segment> walls;
  std::span<const ForceAgent> others;  ///< excludes the person itself
  const SocialForceParams* params = nullptr;
  double time_s = 0.0;                 ///< time at the start of the step [s]
};

class PedestrianModel {
 public:
  virtual ~PedestrianModel() = default;
  virtual BehaviourKind kind() const = 0;
  /// Advances the person by dt [s] and returns the new motion state.
  virtual PedestrianMotion step(const PedestrianMotion& current, const PedestrianContext& ctx,
                                double dt_s) = 0;
  /// True when a non-cycling route has reached its last waypoint (always false otherwise).
  virtual bool finished() const { return false; }
};

/// Stands still at its pose.
class StandingModel final : public PedestrianModel {
 public:
  BehaviourKind kind() const override { return BehaviourKind::kStanding; }
  PedestrianMotion step(const PedestrianMotion& current, const PedestrianContext&, double) override;
};

/// Stands and turns towards a target heading at a fixed rate [rad/s], then stands.
class RotatingModel final : public PedestrianModel {
 public:
  RotatingModel(double target_yaw, double rate_radps) : target_(target_yaw), rate_(rate_radps) {}
  BehaviourKind kind() const override { return BehaviourKind::kRotating; }
  PedestrianMotion step(const PedestrianMotion& current, const PedestrianContext&,
                        double dt_s) override;

 private:
  double target_;
  double rate_;
};

/// Walks a waypoint route with the social force; heading follows the velocity (above 0.05 m/s).
/// A waypoint counts as reached within its radius; a cycling route starts over, otherwise the
/// person stops at the last one and stands there (velocity zero, heading kept, no longer pushed).
class RouteWalkerModel final : public PedestrianModel {
 public:
  RouteWalkerModel(std::vector<Waypoint> route, bool cycle, double desired_speed_mps)
      : route_(std::move(route)), cycle_(cycle), speed_(desired_speed_mps) {}
  BehaviourKind kind() const override { return BehaviourKind::kWalking; }
  PedestrianMotion step(const PedestrianMotion& current, const PedestrianContext& ctx,
                        double dt_s) override;
  bool finished() const override { return next_ >= route_.size(); }
  double desired_speed_mps() const { return speed_; }
  /// Index of the waypoint currently walked to (== route size when finished).
  std::size_t next_index() const { return next_; }

 private:
  std::vector<Waypoint> route_;
  bool cycle_;
  double speed_;
  std::size_t next_ = 0;
};

/// Follows timed key poses, interpolated linearly (yaw along the shorter arc); holds the first
/// pose before its time and the last one after.
class ScriptedModel final : public PedestrianModel {
 public:
  explicit ScriptedModel(std::vector<ScriptedPose> script) : script_(std::move(script)) {}
  BehaviourKind kind() const override { return BehaviourKind::kScripted; }
  PedestrianMotion step(const PedestrianMotion& current, const PedestrianContext& ctx,
                        double dt_s) override;
  /// The scripted pose at time t [s].
  geometry::Pose2D pose_at(double t_s) const;

 private:
  std::vector<ScriptedPose> script_;
};

}  // namespace proxnav::simulation
