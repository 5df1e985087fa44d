#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "proxnav/metrics/paper_claims.hpp"

using namespace proxnav::metrics;

namespace {

ConditionSummary cond(std::string name, double tau, double d_t, double d_min, double psi_p, double psi_i,
                      double success = 1.0, double collisions = 0.0) {
  ConditionSummary c;
  c.condition = std::move(name);
  c.runs = 100;
  c.tau.mean = tau;
  c.d_t.mean = d_t;
  c.d_min.mean = d_min;
  c.psi_personal.mean = psi_p;
  c.psi_intimate.mean = psi_i;
  c.success_rate.mean = success;
  c.collisions.mean = collisions;
  return c;
}

std::string verdicts(const std::vector<Claim>& claims) {
  std::string s;
  for (const auto& c : claims) s += !c.held ? '-' : (*c.held ? 'y' : 'n');
  return s;
}

}  // namespace

TEST(PaperClaims, TheSpecRunHoldsEveryClaimButTheDrop) {
  // The means of the README's 100-iteration run (seed 1).
  const std::vector<ConditionSummary> s{cond("default", 29.87, 7.0203, 0.7245, 13.4101, 2.0596),
                                        cond("concentric", 31.119, 7.3765, 0.8379, 1.6083, 0.0),
                                        cond("proposed", 31.167, 7.3717, 0.6491, 9.5562, 0.0)};
  const auto claims = approach_claims(s);
  ASSERT_EQ(claims.size(), 8u);
  EXPECT_EQ(claims[0].id, "psi_personal_drop");
  EXPECT_EQ(claims[7].id, "no_collisions");
  EXPECT_EQ(verdicts(claims), "nyyyyyyy");
  EXPECT_EQ(claims[0].measured, "3.85 points (13.41 % → 9.56 %); paper 32.03 (39.86 → 7.83 %)");
  EXPECT_EQ(claims[4].measured, "+4.3 % (31.17 s vs 29.87 s); paper -0.1 % (89.28 vs 89.4 s)");
  // With the paired interval of the README's run.
  PairedDifference paired;
  paired.diff.n = 100;
  paired.ci95_low = 2.8512;
  paired.ci95_high = 4.8566;
  EXPECT_EQ(approach_claims(s, {}, &paired)[0].measured,
            "3.85 points (13.41 % → 9.56 %); paired by iteration: 95 % CI 2.85 to 4.86 points (n = 100); "
            "paper 32.03 (39.86 → 7.83 %)");
  EXPECT_EQ(claims[6].measured, "default 100 %, concentric 100 %, proposed 100 %");
  const std::string md = claims_markdown(claims);
  EXPECT_EQ(md.substr(0, md.find("- **yes**")),
            "## The paper's claims, checked\n\n"
            "- **NO** — Ψ personal (ruler) drops by at least 25 points from default to proposed: 3.85 points "
            "(13.41 % → 9.56 %); paper 32.03 (39.86 → 7.83 %)\n");
  EXPECT_NE(md.find("- **yes** — proposed d_min mean within 0.55–0.65 m (the body kept out of r_i): 0.649 m; "
                    "paper 0.57 m\n"),
            std::string::npos);
}

TEST(PaperClaims, EachBarCanFail) {
  // The paper's own drop passes; a d_min above the band, an intimate sample, a slower proposed
  // robot, a failed run and a collision each fail their claim.
  std::vector<ConditionSummary> s{cond("default", 30.0, 7.0, 0.80, 39.86, 0.0),
                                  cond("proposed", 34.6, 5.9, 0.70, 7.83, 0.5, 0.99, 0.01)};
  auto claims = approach_claims(s);
  EXPECT_EQ(verdicts(claims), "yynnnnnn");
  EXPECT_EQ(claims[5].measured, "-15.7 % (5.90 m vs 7.00 m); paper +9.2 % (7.71 vs 7.06 m)");
  // Exactly at the bars: a 25-point drop, d_min 0.65, τ +15 % (34.5 / 30) hold.
  s = {cond("default", 30.0, 7.0, 0.80, 30.0, 0.0), cond("proposed", 34.5, 7.0, 0.65, 5.0, 0.0)};
  EXPECT_EQ(verdicts(approach_claims(s)), "yyyyyyyy");
  // Stricter bars turn them.
  ClaimBars strict;
  strict.psi_personal_drop_points = 30.0;
  strict.d_min_high_m = 0.60;
  strict.tau_d_t_tolerance = 0.10;
  EXPECT_EQ(verdicts(approach_claims(s, strict)), "nynynyyy");
}

TEST(PaperClaims, ConditionsNotRunAreNotJudged) {
  const std::vector<ConditionSummary> only{cond("proposed", 31.0, 7.3, 0.65, 9.5, 0.0)};
  const auto claims = approach_claims(only);
  // The claims about proposed alone are judged without default.
  EXPECT_EQ(verdicts(claims), "--yy--yy");
  EXPECT_EQ(claims[0].measured, "needs the conditions default and proposed; default was not run");
  EXPECT_EQ(claims[2].measured, "0.6500 m; paper 0.57 m");  // on the bar: four decimals
  EXPECT_EQ(claims[3].measured, "0.00 % (default not run); paper 0 / 0");
  EXPECT_EQ(verdicts(approach_claims({})), "--------");
  // A non-finite mean (no run saw a person) is not judged either, nor are the Ψ claims of a
  // condition that saw no one (until session 24 they were: "n--yyyyy").
  std::vector<ConditionSummary> s{cond("default", 30.0, 7.0, 0.7, 13.0, 0.0),
                                  cond("proposed", 30.0, 7.0, std::numeric_limits<double>::quiet_NaN(), 9.0, 0.0)};
  EXPECT_EQ(verdicts(approach_claims(s)), "----yyyy");
  // Just above the bar, printed so that it shows: 0.650174 m is not within 0.55-0.65.
  s[1].d_min.mean = 0.650174;
  const auto above = approach_claims(s);
  EXPECT_EQ(verdicts(above).substr(2, 1), "n");
  EXPECT_EQ(above[2].measured, "0.6502 m; paper 0.57 m");
}

// Conditions that ran but give a claim no figure (nobody seen: d_min NaN; the robot never moved:
// d_t 0 under default; no Ψ sample) leave it not judged, with the reason, and never print nan.
TEST(PaperClaims, MissingFiguresAreNotJudgedWithTheirReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ConditionSummary> s{cond("default", 0.15, 0.0, nan, 0.0, 0.0, 0.0),
                                  cond("concentric", 0.15, 0.0, nan, 0.0, 0.0, 0.0),
                                  cond("proposed", 0.15, 0.0, nan, 0.0, 0.0, 0.0)};
  // Every run failed at once (person lost: p1) and saw no one: the Ψ claims and τ are not judged
  // either (until session 24 Ψ intimate 0 and τ within 15 % held, and the drop was NO at
  // 0.00 points); success is a real NO, no collisions a real yes.
  auto claims = approach_claims(s);
  EXPECT_EQ(verdicts(claims), "------ny");
  EXPECT_EQ(claims[0].measured, "n/a: no person was seen under default and proposed; paper 32.03 (39.86 → 7.83 %)");
  EXPECT_EQ(claims[1].measured, "n/a: no person was seen under proposed and default; paper 0.57 vs 0.68 m");
  EXPECT_EQ(claims[2].measured, "n/a: no person was seen under proposed; paper 0.57 m");
  EXPECT_EQ(claims[3].measured, "n/a: no person was seen under proposed (default 0.00 %); paper 0 / 0");
  EXPECT_EQ(claims[4].measured,
            "n/a: every run failed under proposed and default (0.15 s vs 0.15 s); paper -0.1 % (89.28 vs 89.4 s)");
  EXPECT_EQ(claims[5].measured,
            "n/a: default travelled no distance (0.00 m vs 0.00 m); paper +9.2 % (7.71 vs 7.06 m)");
  for (std::size_t i : {0u, 1u, 2u, 3u, 4u, 5u}) EXPECT_TRUE(claims[i].no_figure) << i;
  EXPECT_FALSE(claims[6].no_figure);
  const std::string md = claims_markdown(claims);
  EXPECT_EQ(md.find("nan"), std::string::npos) << md;
  EXPECT_NE(md.find("- **not judged** — proposed ends closer to the person than default (d_min mean lower): n/a: "
                    "no person was seen under proposed and default"),
            std::string::npos)
      << md;
  // A person seen, but every proposed run failed: the Ψ claims are judged, τ and d_t are not.
  {
    std::vector<ConditionSummary> f{cond("default", 30.0, 7.0, 0.72, 13.4, 0.0, 1.0),
                                    cond("proposed", 12.0, 3.0, 0.64, 9.6, 0.0, 0.0)};
    const auto fc = approach_claims(f);
    EXPECT_EQ(verdicts(fc), "nyyy--ny");
    EXPECT_EQ(fc[4].measured, "n/a: every run failed under proposed (12.00 s vs 30.00 s); paper -0.1 % (89.28 vs 89.4 s)");
    EXPECT_EQ(fc[5].measured, "n/a: every run failed under proposed (3.00 m vs 7.00 m); paper +9.2 % (7.71 vs 7.06 m)");
    // One proposed run of a hundred succeeded: the means are judged (failed runs included).
    f[1].success_rate.mean = 0.01;
    EXPECT_EQ(verdicts(approach_claims(f)), "nyyynnny");
  }
  // No Ψ sample in any run of proposed (the runs ended before their first tick).
  s[2].psi_personal.mean = s[2].psi_intimate.mean = nan;
  s[0].tau.mean = 0.0;
  claims = approach_claims(s);
  EXPECT_EQ(verdicts(claims), "-----" "-ny");
  EXPECT_EQ(claims[0].measured, "n/a: no Ψ sample under proposed; paper 32.03 (39.86 → 7.83 %)");
  EXPECT_EQ(claims[3].measured, "n/a: no Ψ sample under proposed (default 0.00 %); paper 0 / 0");
  EXPECT_EQ(claims[4].measured, "n/a: default took no time (0.15 s vs 0.00 s); paper -0.1 % (89.28 vs 89.4 s)");
  EXPECT_EQ(claims_markdown(claims).find("nan"), std::string::npos);
  // Escort: no sample of the person in a condition's window has no mean distance.
  std::vector<EscortFigures> e{{"proposed", 1, 0.75, 0.25, 1.0, nan}, {"concentric", 1, 0.0, 1.0, 1.0, 1.0}};
  const auto ec = escort_claims(e);
  EXPECT_EQ(verdicts(ec), "yyy-");
  EXPECT_EQ(ec[3].measured, "n/a: no sample of the person in the action's window under proposed");
  EXPECT_EQ(claims_markdown(ec).find("nan"), std::string::npos);
}

TEST(PaperClaims, ConditionsListedWithoutRunsAreNotRun) {
  // An experiment stopped during its default runs: concentric and proposed are listed with no
  // runs (NaN means). Nothing is judged on them, and their NaN never shows.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto empty = [&](std::string name) {
    ConditionSummary c = cond(std::move(name), nan, nan, nan, nan, nan, nan, nan);
    c.runs = 0;
    return c;
  };
  std::vector<ConditionSummary> s{cond("default", 30.0, 7.0, 0.7, 13.48, 2.0), empty("concentric"),
                                  empty("proposed")};
  auto claims = approach_claims(s);
  EXPECT_EQ(verdicts(claims), "--------");
  EXPECT_EQ(claims[0].measured, "needs the conditions default and proposed; proposed was not run");
  EXPECT_EQ(claims[6].measured, "default 100 %, concentric not run, proposed not run");
  EXPECT_EQ(claims[7].measured, "default 0.00 per run, concentric not run, proposed not run");
  EXPECT_EQ(claims_markdown(claims).find("nan"), std::string::npos);
  // A condition that ran and failed fails the every-condition claims even so.
  s[0].success_rate.mean = 0.99;
  s[0].collisions.mean = 0.01;
  EXPECT_EQ(verdicts(approach_claims(s)), "------nn");
}

TEST(PaperClaims, EscortClaimsOnBothSidesOfTheirBars) {
  // The README's escort run: proposed 74 % beside in the open, 86 % behind in the doorway;
  // concentric 100 % behind, farther away.
  std::vector<EscortFigures> s{{"proposed", 1, 0.7356, 0.2644, 0.857, 0.78},
                               {"concentric", 1, 0.0, 1.0, 1.0, 1.00}};
  auto claims = escort_claims(s);
  ASSERT_EQ(claims.size(), 4u);
  EXPECT_EQ(claims[0].id, "escort_beside_in_open");
  EXPECT_EQ(claims[3].id, "escort_concentric_farther");
  EXPECT_EQ(verdicts(claims), "yyyy");
  EXPECT_EQ(claims[0].measured, "74 % beside");
  EXPECT_EQ(claims[3].measured, "1.00 m vs 0.78 m");
  // Exactly half is not "most"; a concentric robot as close as the proposed one is not farther.
  s = {{"proposed", 1, 0.5, 0.5, 0.5, 0.8}, {"concentric", 1, 0.6, 0.4, 1.0, 0.8}};
  EXPECT_EQ(verdicts(escort_claims(s)), "nnnn");
  // A condition without runs is not judged.
  s = {{"proposed", 1, 0.75, 0.25, 1.0, 0.7}, {"concentric", 0, 0.0, 0.0, 0.0, 0.0}};
  claims = escort_claims(s);
  EXPECT_EQ(verdicts(claims), "yy--");
  EXPECT_EQ(claims[2].measured, "needs the condition concentric, which was not run");
  // No time in the doorway (a box she never entered): no figure, not "0 % behind" refuted.
  const double none = std::numeric_limits<double>::quiet_NaN();
  s = {{"proposed", 1, 0.65, 0.35, none, 0.78}, {"concentric", 1, 0.0, 1.0, none, 1.00}};
  claims = escort_claims(s);
  EXPECT_EQ(verdicts(claims), "y-yy");
  EXPECT_EQ(claims[1].measured, "no figure: the person spent no time in the doorway");
}
