// Diff-drive kinematics (see diff_drive.hpp).
#include "proxnav/simulation/diff_drive.hpp"

#include <algorithm>
#include <cmath>

namespace proxnav::simulation {

geometry::Pose2D integrate_arc(const geometry::Pose2D& pose, const geometry::Twist2D& twist,
                               double dt_s) {
  const double th = pose.yaw;
  const double dth = twist.w * dt_s;
  geometry::Pose2D out;
  if (std::abs(dth) < 1e-12) {
    out.x = pose.x + twist.v * dt_s * std::cos(th);
    out.y = pose.y + twist.v * dt_s * std::sin(th);
  } else {
    // Circle of radius v/w: x' = x + v/w (sin(θ+wt) − sin θ), y' = y − v/w (cos(θ+wt) − cos θ).
    const double r = twist.v / twist.w;
    out.x = pose.x + r * (std::sin(th + dth) - std::sin(th));
    out.y = pose.y - r * (std::cos(th + dth) - std::cos(th));
  }
  out.yaw = geometry::normalize_angle(th + dth);
  return out;
}

geometry::Twist2D limit_command(const geometry::Twist2D& command, const geometry::Twist2D& current,
                                const RobotSpec& limits, double dt_s) {
  auto finite_or_zero = [](double x) { return std::isfinite(x) ? x : 0.0; };
  double v = std::clamp(finite_or_zero(command.v), -limits.max_reverse_mps, limits.max_v_mps);
  double w = std::clamp(finite_or_zero(command.w), -limits.max_w_radps, limits.max_w_radps);
  const double dv = limits.max_acc_v_mps2 * dt_s;
  const double dw = limits.max_acc_w_radps2 * dt_s;
  v = std::clamp(v, current.v - dv, current.v + dv);
  w = std::clamp(w, current.w - dw, current.w + dw);
  return {v, w};
}

}  // namespace proxnav::simulation
