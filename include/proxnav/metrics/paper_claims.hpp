// The approach experiment's claims (paper Table 1, SPEC §8, issue 6) checked against a run's
// condition summaries: which directions our run reproduces, each with its measured figure.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "proxnav/metrics/statistics.hpp"

namespace proxnav::metrics {

/// The bars of the checks (issue 6's acceptance; change them to ask other questions).
struct ClaimBars {
  double psi_personal_drop_points = 25.0;  ///< Ψ personal (ruler) default − proposed, at least [points]
  double d_min_low_m = 0.55;               ///< proposed d_min mean within [low, high]
  double d_min_high_m = 0.65;
  double tau_d_t_tolerance = 0.15;         ///< |proposed / default − 1| at most, for τ and d_t
};

/// One claim and what the run measured. `held` is empty when a condition the claim compares
/// was not run (e.g. `--conditions proposed`), or when they ran but a figure the claim needs has
/// none (no_figure: no person was seen, no Ψ sample, a change against a default of 0; for the Ψ
/// claims no person seen by any run of a condition, for τ and d_t every run of one failed);
/// `measured` then reads "n/a: <why> under <condition>".
struct Claim {
  std::string id;        ///< stable key: psi_personal_drop, d_min_closer, d_min_band, ...
  std::string claim;     ///< the claim with its bar, e.g. "Ψ personal (ruler) drops by ≥ 25 points ..."
  std::string measured;  ///< the figures it was judged on, and the paper's
  std::optional<bool> held;
  bool no_figure = false;  ///< not judged for want of a figure (the verdict reads "not judged")
};

/// The checks, in this order: psi_personal_drop, d_min_closer, d_min_band,
/// psi_intimate_proposed_zero, tau_within, d_t_within (those compare the conditions named
/// "default" and "proposed"), success_all, no_collisions (every condition given). A condition
/// listed with no runs (an interrupted experiment) counts as not run: the pair claims are not
/// judged, and the every-condition claims only fail (a condition that ran failed) or wait.
/// `psi_drop_paired`, when given (the runs of default and proposed paired by iteration: the same
/// heading), adds its 95 % confidence interval to the drop's measured figures; the claim is
/// judged on the means either way.
std::vector<Claim> approach_claims(std::span<const ConditionSummary> conditions, const ClaimBars& bars = {},
                                   const PairedDifference* psi_drop_paired = nullptr);

/// The escort experiment's figures of one condition (means over its runs; shares 0..1).
struct EscortFigures {
  std::string condition;
  std::size_t runs = 0;
  double beside_share_open = 0.0;     ///< beside / time outside the doorway
  double behind_share_open = 0.0;     ///< behind / time outside the doorway
  double behind_share_doorway = 0.0;  ///< behind / time in the doorway (NaN: no time there, not judged)
  double mean_distance_m = 0.0;
};

/// The paper's escort claims (SPEC §8): escort_beside_in_open (proposed beside more than half
/// of the open-space time), escort_behind_in_doorway (proposed behind more than half of the
/// doorway time), escort_concentric_behind (concentric behind more than half of the open-space
/// time), escort_concentric_farther (concentric's mean distance above proposed's). A claim
/// whose condition was not run (or has no runs, or non-finite figures) is not judged.
std::vector<Claim> escort_claims(std::span<const EscortFigures> conditions);

/// A Markdown section "## The paper's claims, checked": one line per claim,
/// `- **yes** | **NO** | **not run** | **not judged** — claim: measured` (not judged: the
/// conditions ran, but a figure has none, Claim::no_figure).
std::string claims_markdown(const std::vector<Claim>& claims);

}  // namespace proxnav::metrics
