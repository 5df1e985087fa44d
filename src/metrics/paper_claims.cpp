// The paper's approach and escort claims, judged on measured condition figures.
#include "proxnav/metrics/paper_claims.hpp"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <utility>

namespace proxnav::metrics {
namespace {

std::string f(const char* format, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// The condition named `name` (a ConditionSummary or EscortFigures), or nullptr.
template <class T>
const T* find(std::span<const T> cs, const std::string& name) {
  for (const auto& c : cs) {
    if (c.condition == name) return &c;
  }
  return nullptr;
}

bool finite(double a, double b) { return std::isfinite(a) && std::isfinite(b); }

/// Relative change of `p` against `d` as a signed percentage, e.g. "+4.3 %".
std::string relative(double p, double d) { return f("%+.1f %%", 100.0 * (p / d - 1.0)); }

/// `v` in `format`, or "n/a" when it has no figure (NaN: no run gave one).
std::string figure(const char* format, double v) { return std::isfinite(v) ? f(format, v) : "n/a"; }

/// "n/a: <why> under default and proposed": the conditions among `named` whose figure is not
/// finite. The claim is then not judged (Claim::no_figure).
std::string no_figure(const std::string& why, std::initializer_list<std::pair<std::string, double>> named) {
  std::string who;
  for (const auto& [condition, v] : named) {
    if (std::isfinite(v)) continue;
    who += (who.empty() ? "" : " and ") + condition;
  }
  return "n/a: " + why + " under " + who;
}

/// Finite (d_min) when some run of `s` saw a person, NaN when none did: a Ψ of such runs is 0 %
/// for want of anyone to intrude on, not a figure of the protocol.
double seen(const ConditionSummary& s) { return s.d_min.mean; }

/// 1 when some run of `s` succeeded, NaN when every one failed: a failed run's τ and d_t are
/// not the protocol's.
double completed(const ConditionSummary& s) {
  return s.success_rate.mean > 0.0 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::vector<Claim> approach_claims(std::span<const ConditionSummary> conditions, const ClaimBars& bars,
                                   const PairedDifference* psi_drop_paired) {
  std::vector<Claim> out;
  // A condition listed without runs (an interrupted experiment) was not run: it has no figures.
  auto with_runs = [](const ConditionSummary* s) { return s != nullptr && s->runs > 0 ? s : nullptr; };
  const ConditionSummary* d = with_runs(find(conditions, "default"));
  const ConditionSummary* p = with_runs(find(conditions, "proposed"));
  // A claim comparing default and proposed: judged only when both ran and its inputs are finite.
  auto pair_claim = [&](std::string id, std::string claim, auto&& judge) {
    Claim c{std::move(id), std::move(claim), "", std::nullopt};
    if (d == nullptr || p == nullptr) {
      c.measured = std::string("needs the conditions default and proposed; ") +
                   (d == nullptr ? "default" : "proposed") + " was not run";
    } else {
      judge(c, *d, *p);
    }
    out.push_back(std::move(c));
  };

  pair_claim("psi_personal_drop",
             "Ψ personal (ruler) drops by at least " + f("%g", bars.psi_personal_drop_points) +
                 " points from default to proposed",
             [&](Claim& c, const ConditionSummary& dd, const ConditionSummary& pp) {
               const double a = dd.psi_personal.mean, b = pp.psi_personal.mean;
               if (!finite(a, b)) {
                 c.measured = no_figure("no Ψ sample", {{"default", a}, {"proposed", b}}) +
                              "; paper 32.03 (39.86 → 7.83 %)";
                 c.no_figure = true;
                 return;
               }
               if (!finite(seen(dd), seen(pp))) {
                 c.measured = no_figure("no person was seen", {{"default", seen(dd)}, {"proposed", seen(pp)}}) +
                              "; paper 32.03 (39.86 → 7.83 %)";
                 c.no_figure = true;
                 return;
               }
               c.measured = f("%.2f points", a - b) + " (" + f("%.2f %%", a) + " → " + f("%.2f %%", b) + ")";
               if (psi_drop_paired != nullptr && std::isfinite(psi_drop_paired->ci95_low)) {
                 c.measured += "; paired by iteration: 95 % CI " + f("%.2f", psi_drop_paired->ci95_low) + " to " +
                               f("%.2f", psi_drop_paired->ci95_high) + " points (n = " +
                               std::to_string(psi_drop_paired->diff.n) + ")";
               }
               c.measured += "; paper 32.03 (39.86 → 7.83 %)";
               c.held = a - b >= bars.psi_personal_drop_points;
             });
  pair_claim("d_min_closer", "proposed ends closer to the person than default (d_min mean lower)",
             [&](Claim& c, const ConditionSummary& dd, const ConditionSummary& pp) {
               const double a = dd.d_min.mean, b = pp.d_min.mean;
               if (!finite(a, b)) {
                 c.measured = no_figure("no person was seen", {{"proposed", b}, {"default", a}}) +
                              "; paper 0.57 vs 0.68 m";
                 c.no_figure = true;
                 return;
               }
               c.measured = f("%.3f m", b) + " vs " + f("%.3f m", a) + "; paper 0.57 vs 0.68 m";
               c.held = b < a;
             });
  // A claim about proposed alone: judged when proposed ran (default's figure shown if it did).
  auto proposed_claim = [&](std::string id, std::string claim, auto&& judge) {
    Claim c{std::move(id), std::move(claim), "", std::nullopt};
    if (p == nullptr) c.measured = "needs the condition proposed, which was not run";
    else judge(c, *p);
    out.push_back(std::move(c));
  };
  proposed_claim("d_min_band",
                 "proposed d_min mean within " + f("%.2f", bars.d_min_low_m) + "–" +
                     f("%.2f m", bars.d_min_high_m) + " (the body kept out of r_i)",
                 [&](Claim& c, const ConditionSummary& pp) {
                   const double b = pp.d_min.mean;
                   if (!std::isfinite(b)) {
                     c.measured = no_figure("no person was seen", {{"proposed", b}}) + "; paper 0.57 m";
                     c.no_figure = true;
                     return;
                   }
                   // Four decimals where three would round onto the bar (0.650174 is above 0.65).
                   const bool near_bar = std::abs(b - bars.d_min_high_m) < 0.0005 || std::abs(b - bars.d_min_low_m) < 0.0005;
                   c.measured = f(near_bar ? "%.4f m" : "%.3f m", b) + "; paper 0.57 m";
                   c.held = b >= bars.d_min_low_m && b <= bars.d_min_high_m;
                 });
  proposed_claim("psi_intimate_proposed_zero", "Ψ intimate (ruler) is 0 under proposed",
                 [&](Claim& c, const ConditionSummary& pp) {
                   const double b = pp.psi_intimate.mean;
                   const std::string by_default =
                       " (default " + (d == nullptr ? std::string("not run") : figure("%.2f %%", d->psi_intimate.mean)) +
                       "); paper 0 / 0";
                   if (!std::isfinite(b) || !std::isfinite(seen(pp))) {
                     c.measured = no_figure(std::isfinite(b) ? "no person was seen" : "no Ψ sample",
                                            {{"proposed", std::isfinite(b) ? seen(pp) : b}}) +
                                  by_default;
                     c.no_figure = true;
                     return;
                   }
                   c.measured = f("%.2f %%", b) + by_default;
                   c.held = b == 0.0;
                 });
  // `none`: what default's 0 means ("travelled no distance"); a change against 0 has no figure.
  auto within = [&](const char* id, const char* name, MeanStd ConditionSummary::*field, const char* unit,
                    const char* none, const char* paper) {
    pair_claim(id,
               std::string(name) + " of proposed within " + f("%.0f %%", 100.0 * bars.tau_d_t_tolerance) +
                   " of default",
               [&](Claim& c, const ConditionSummary& dd, const ConditionSummary& pp) {
                 const double a = (dd.*field).mean, b = (pp.*field).mean;
                 const std::string figures = " (" + figure(unit, b) + " vs " + figure(unit, a) + "); paper " + paper;
                 if (!finite(a, b) || a == 0.0) {
                   c.measured = (finite(a, b) ? "n/a: default " + std::string(none)
                                              : no_figure("no run", {{"proposed", b}, {"default", a}})) +
                                figures;
                   c.no_figure = true;
                   return;
                 }
                 if (!finite(completed(pp), completed(dd))) {
                   c.measured = no_figure("every run failed", {{"proposed", completed(pp)}, {"default", completed(dd)}}) +
                                figures;
                   c.no_figure = true;
                   return;
                 }
                 c.measured = relative(b, a) + figures;
                 c.held = std::abs(b / a - 1.0) <= bars.tau_d_t_tolerance;
               });
  };
  within("tau_within", "τ", &ConditionSummary::tau, "%.2f s", "took no time", "-0.1 % (89.28 vs 89.4 s)");
  within("d_t_within", "d_t", &ConditionSummary::d_t, "%.2f m", "travelled no distance", "+9.2 % (7.71 vs 7.06 m)");

  // Every condition given: success and collisions.
  auto every = [&](std::string id, std::string claim, MeanStd ConditionSummary::*field, double scale,
                   const char* unit, double expected) {
    Claim c{std::move(id), std::move(claim), "", std::nullopt};
    bool all = true, every_ran = !conditions.empty();
    for (const auto& s : conditions) {
      const double v = (s.*field).mean;
      c.measured += (c.measured.empty() ? "" : ", ") + s.condition + " " +
                    (s.runs == 0 ? std::string("not run") : f(unit, scale * v));
      every_ran = every_ran && s.runs > 0;
      if (s.runs > 0) all = all && std::isfinite(v) && v == expected;
    }
    if (conditions.empty()) {
      c.measured = "no condition was run";
    } else if (every_ran || !all) {
      c.held = all;  // a failure among the conditions that ran is a failure whatever the rest do
    }
    out.push_back(std::move(c));
  };
  every("success_all", "success 100 % in every condition", &ConditionSummary::success_rate, 100.0, "%.0f %%",
        1.0);
  every("no_collisions", "no collisions in any condition", &ConditionSummary::collisions, 1.0, "%.2f per run",
        0.0);
  return out;
}

std::vector<Claim> escort_claims(std::span<const EscortFigures> conditions) {
  // A condition without runs has no figures to judge.
  auto with_runs = [](const EscortFigures* e) { return e != nullptr && e->runs > 0 ? e : nullptr; };
  const EscortFigures* p = with_runs(find(conditions, "proposed"));
  const EscortFigures* k = with_runs(find(conditions, "concentric"));
  std::vector<Claim> out;
  // `need_p` / `need_k`: the claim compares proposed / concentric; `judge` fills it when they ran.
  auto claim = [&](std::string id, std::string text, bool need_p, bool need_k, auto&& judge) {
    Claim c{std::move(id), std::move(text), "", std::nullopt};
    if ((need_p && p == nullptr) || (need_k && k == nullptr)) {
      c.measured = std::string("needs the condition ") + (need_p && p == nullptr ? "proposed" : "concentric") +
                   ", which was not run";
    } else {
      judge(c);
    }
    out.push_back(std::move(c));
  };
  // "Most of the time": the condition's share (0..1) of `field` is above one half.
  auto most = [&](const char* id, const char* text, const EscortFigures* const& who, bool is_p,
                  double EscortFigures::*field, const char* word, const char* where) {
    claim(id, text, is_p, !is_p, [&](Claim& c) {
      const double v = who->*field;
      if (!std::isfinite(v)) {
        c.measured = std::string("no figure: the person spent no time ") + where;
        c.no_figure = true;
        return;
      }
      c.measured = f("%.0f %%", 100.0 * v) + " " + word;
      c.held = v > 0.5;
    });
  };
  most("escort_beside_in_open", "proposed walks beside the person most of the open-space time", p, true,
       &EscortFigures::beside_share_open, "beside", "in open space");
  most("escort_behind_in_doorway", "proposed drops behind in the doorway (most of the doorway time)", p, true,
       &EscortFigures::behind_share_doorway, "behind", "in the doorway");
  most("escort_concentric_behind", "concentric stays behind (most of the open-space time)", k, false,
       &EscortFigures::behind_share_open, "behind", "in open space");
  claim("escort_concentric_farther", "concentric stays farther away than proposed (mean distance)", true, true,
        [&](Claim& c) {
          if (!finite(k->mean_distance_m, p->mean_distance_m)) {
            c.measured = no_figure("no sample of the person in the action's window",
                                   {{"concentric", k->mean_distance_m}, {"proposed", p->mean_distance_m}});
            c.no_figure = true;
            return;
          }
          c.measured = f("%.2f m", k->mean_distance_m) + " vs " + f("%.2f m", p->mean_distance_m);
          c.held = k->mean_distance_m > p->mean_distance_m;
        });
  return out;
}

std::string claims_markdown(const std::vector<Claim>& claims) {
  std::string out = "## The paper's claims, checked\n\n";
  for (const auto& c : claims) {
    const char* verdict = c.held.has_value() ? (*c.held ? "yes" : "NO") : c.no_figure ? "not judged" : "not run";
    out += std::string("- **") + verdict + "** — " + c.claim + ": " + c.measured + "\n";
  }
  return out;
}

}  // namespace proxnav::metrics
