// Tests of the EEPA normal force law against closed forms written here independently (std::pow
// everywhere, no fast paths), along scripted overlap paths; and the friction and rolling load of
// the repository's EEPA pairs, whose table the header carries.
#include "virtual_planter/dem/eepa_normal_force.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "virtual_planter/dem/contact_law.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/sowing/scenario.hpp"

namespace vp::dem {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Params {
  double e_star = 1e7;   // Pa
  double r_star = 1e-3;  // m
  double lambda_p = 0.5;
  double n = 1.5;
  double chi = 1.5;
  double dgamma = 20.0;  // J/m^2
  double f0 = -1e-4;     // N
};

void PrintTo(const Params& p, std::ostream* os) {
  *os << "{E*=" << p.e_star << " R*=" << p.r_star << " lambda_p=" << p.lambda_p << " n=" << p.n
      << " chi=" << p.chi << " dgamma=" << p.dgamma << " f0=" << p.f0 << "}";
}

EepaParameters to_parameters(const Params& p) {
  EepaParameters e;
  e.plasticity_ratio = p.lambda_p;
  e.loading_exponent = p.n;
  e.adhesion_exponent = p.chi;
  e.surface_energy = p.dgamma;
  e.pull_off_force = p.f0;
  return e;
}

EepaLaw law_of(const Params& p) {
  return make_eepa_law(to_parameters(p), p.e_star, p.r_star);
}

// Closed forms of the three branches for a given delta_max.
struct Ref {
  double k1, k2, n, chi, f0, dp, dp_n, f_min, dmin, k_adh;
  double load(double d) const { return f0 + k1 * std::pow(d, n); }
  double unload(double d) const { return f0 + k2 * (std::pow(d, n) - dp_n); }
  double adh(double d) const { return f0 - k_adh * std::pow(d, chi); }
  // Antiderivatives (work integrals) of the branches.
  double g_load(double d) const { return f0 * d + k1 * std::pow(d, n + 1) / (n + 1); }
  double g_unload(double d) const {
    return f0 * d + k2 * (std::pow(d, n + 1) / (n + 1) - dp_n * d);
  }
  double g_adh(double d) const { return f0 * d - k_adh * std::pow(d, chi + 1) / (chi + 1); }
};

Ref reference(const Params& p, double dmax) {
  Ref r{};
  r.n = p.n;
  r.chi = p.chi;
  r.f0 = p.f0;
  r.k1 = 4.0 / 3.0 * p.e_star * std::pow(p.r_star, 2.0 - p.n);
  r.k2 = r.k1 / (1.0 - p.lambda_p);
  r.dp = std::pow(p.lambda_p, 1.0 / p.n) * dmax;
  r.dp_n = std::pow(r.dp, p.n);
  const double a_p = std::sqrt(p.r_star * r.dp);
  r.f_min = -1.5 * kPi * p.dgamma * a_p;
  const double dmin_n = r.dp_n + (r.f_min - r.f0) / r.k2;
  r.dmin = dmin_n > 0 ? std::pow(dmin_n, 1.0 / p.n) : 0.0;
  r.k_adh = dmin_n > 0 ? (r.f0 - r.f_min) / std::pow(r.dmin, p.chi) : 0.0;
  return r;
}

// One piece of a scripted path: delta goes from `from` to `to` on `branch`, with the branch
// constants of delta_max = dmax (the loading branch uses delta itself).
struct Segment {
  double from, to;
  EepaBranch branch;
  double dmax;
};

struct Sample {
  double delta;
  EepaForce f;
  double expected;
  EepaBranch expected_branch;
  bool at_switch;  // first or last point of its segment
};

double expected_force(const Params& p, const Segment& s, double d) {
  switch (s.branch) {
    case EepaBranch::kLoading:
      return reference(p, d).load(d);
    case EepaBranch::kUnloading:
      return reference(p, s.dmax).unload(d);
    case EepaBranch::kAdhesive:
      return reference(p, s.dmax).adh(d);
  }
  return 0.0;
}

double segment_work(const Params& p, const Segment& s) {
  const Ref r = reference(p, s.dmax);
  switch (s.branch) {
    case EepaBranch::kLoading:
      return r.g_load(s.to) - r.g_load(s.from);
    case EepaBranch::kUnloading:
      return r.g_unload(s.to) - r.g_unload(s.from);
    case EepaBranch::kAdhesive:
      return r.g_adh(s.to) - r.g_adh(s.from);
  }
  return 0.0;
}

// Runs the law along the segments (n_per steps each, segment ends included exactly).
std::vector<Sample> run_path(const EepaLaw& law, const Params& p, const std::vector<Segment>& segs,
                             int n_per, double& delta_max) {
  std::vector<Sample> out;
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    for (int i = (k == 0 ? 0 : 1); i <= n_per; ++i) {
      const double d = (i == n_per) ? s.to : s.from + (s.to - s.from) * i / n_per;
      Sample smp;
      smp.delta = d;
      smp.f = eepa_normal_force(law, d, delta_max);
      smp.expected = expected_force(p, s, d);
      smp.expected_branch = s.branch;
      smp.at_switch = (i == 0 || i == n_per);
      out.push_back(smp);
    }
  }
  return out;
}

const char* name(EepaBranch b) {
  switch (b) {
    case EepaBranch::kLoading:
      return "loading";
    case EepaBranch::kUnloading:
      return "unloading";
    case EepaBranch::kAdhesive:
      return "adhesive";
  }
  return "?";
}

// The scripted path of the brief: load to d1, unload onto the adhesive branch (to da), reload
// past the previous maximum (to d2), unload and pull apart (to ds ~ 0), then separate.
struct Script {
  double ds, d1, da, d2;
  Ref r1, r2;
  std::vector<Segment> segs;
  std::vector<double> switches;  // predicted branch-switch overlaps, in path order
};

Script make_script(const Params& p) {
  Script sc;
  sc.d1 = 0.01 * p.r_star;
  sc.d2 = 1.5 * sc.d1;
  sc.ds = 1e-9 * sc.d1;
  sc.r1 = reference(p, sc.d1);
  sc.r2 = reference(p, sc.d2);
  sc.da = 0.25 * sc.r1.dmin;
  using B = EepaBranch;
  sc.segs = {
      {sc.ds, sc.d1, B::kLoading, 0.0},          {sc.d1, sc.r1.dmin, B::kUnloading, sc.d1},
      {sc.r1.dmin, sc.da, B::kAdhesive, sc.d1},  {sc.da, sc.r1.dmin, B::kAdhesive, sc.d1},
      {sc.r1.dmin, sc.d1, B::kUnloading, sc.d1}, {sc.d1, sc.d2, B::kLoading, 0.0},
      {sc.d2, sc.r2.dmin, B::kUnloading, sc.d2}, {sc.r2.dmin, sc.ds, B::kAdhesive, sc.d2},
  };
  sc.switches = {sc.d1, sc.r1.dmin, sc.r1.dmin, sc.d1, sc.d2, sc.r2.dmin};
  return sc;
}

class EepaPath : public ::testing::TestWithParam<Params> {};

TEST_P(EepaPath, ForceMatchesClosedFormOfPredictedBranchAtEverySample) {
  const Params p = GetParam();
  const EepaLaw law = law_of(p);
  const Script sc = make_script(p);
  ASSERT_GT(sc.r1.dmin, 2 * sc.da);
  ASSERT_GT(sc.r2.dmin, sc.ds);
  double dmax = 0.0;
  const auto samples = run_path(law, p, sc.segs, 4000, dmax);
  const double f_scale = sc.r2.load(sc.d2);
  for (const Sample& s : samples) {
    ASSERT_NEAR(s.f.force, s.expected, 1e-11 * f_scale) << "delta=" << s.delta;
    if (!s.at_switch) {
      ASSERT_EQ(s.f.branch, s.expected_branch) << "delta=" << s.delta << " got " << name(s.f.branch)
                                               << " want " << name(s.expected_branch);
    }
  }
  // Separation ends the contact and clears the history.
  EXPECT_EQ(eepa_normal_force(law, 0.0, dmax).force, 0.0);
  EXPECT_EQ(dmax, 0.0);
  EXPECT_EQ(eepa_normal_force(law, -1e-6, dmax).force, 0.0);
}

TEST_P(EepaPath, BranchSwitchesWherePredictedAndForceIsContinuous) {
  const Params p = GetParam();
  const EepaLaw law = law_of(p);
  const Script sc = make_script(p);
  double dmax = 0.0;
  const int n_per = 4000;
  const auto samples = run_path(law, p, sc.segs, n_per, dmax);
  // Largest step of the path.
  double h = 0.0;
  for (size_t i = 1; i < samples.size(); ++i) {
    h = std::max(h, std::fabs(samples[i].delta - samples[i - 1].delta));
  }
  std::vector<double> seen;
  for (size_t i = 1; i < samples.size(); ++i) {
    const Sample& a = samples[i - 1];
    const Sample& b = samples[i];
    if (a.f.branch == b.f.branch) continue;
    seen.push_back(b.delta);
    // Continuity: the jump across a switch is bounded by the steepest branch slope times the
    // step (all slopes grow with delta for exponents >= 1, so the larger overlap bounds them).
    const double d = std::max(a.delta, b.delta);
    const double slope = std::max(std::fabs(eepa_branch_stiffness(law, d, a.f)),
                                  std::fabs(eepa_branch_stiffness(law, d, b.f)));
    const double jump = std::fabs(b.f.force - a.f.force);
    EXPECT_LE(jump, 1.01 * slope * std::fabs(b.delta - a.delta) + 1e-15)
        << name(a.f.branch) << " -> " << name(b.f.branch) << " at delta=" << b.delta;
  }
  ASSERT_EQ(seen.size(), sc.switches.size());
  for (size_t k = 0; k < seen.size(); ++k) {
    EXPECT_NEAR(seen[k], sc.switches[k], 1.0001 * h) << "switch " << k;
  }
}

TEST_P(EepaPath, NoJumpAtSwitchPointsFromEitherSide) {
  const Params p = GetParam();
  const EepaLaw law = law_of(p);
  const Script sc = make_script(p);
  const double eps = 1e-9 * sc.d1;
  const double f_scale = sc.r1.load(sc.d1);
  // Loading -> unloading at delta_max.
  double dmax = sc.d1;
  const EepaForce at_max = eepa_normal_force(law, sc.d1, dmax);
  const EepaForce below = eepa_normal_force(law, sc.d1 - eps, dmax);
  EXPECT_EQ(at_max.branch, EepaBranch::kLoading);
  EXPECT_EQ(below.branch, EepaBranch::kUnloading);
  EXPECT_NEAR(at_max.force, below.force, 2 * eepa_branch_stiffness(law, sc.d1, below) * eps);
  // Unloading -> adhesive at delta_min, both sides, same history.
  const EepaForce above_min = eepa_normal_force(law, sc.r1.dmin + eps, dmax);
  const EepaForce below_min = eepa_normal_force(law, sc.r1.dmin - eps, dmax);
  EXPECT_EQ(above_min.branch, EepaBranch::kUnloading);
  EXPECT_EQ(below_min.branch, EepaBranch::kAdhesive);
  EXPECT_NEAR(above_min.force, below_min.force, 1e-6 * f_scale);
  EXPECT_NEAR(above_min.force, sc.r1.f_min, 1e-6 * f_scale);
  EXPECT_EQ(dmax, sc.d1);  // history untouched below the maximum
}

TEST_P(EepaPath, LargestPullEqualsFmin) {
  const Params p = GetParam();
  const EepaLaw law = law_of(p);
  const Script sc = make_script(p);
  double dmax = 0.0;
  const auto samples = run_path(law, p, sc.segs, 4000, dmax);
  double min_first = 1e300;   // before the reload past d1
  double min_second = 1e300;  // after it
  bool past = false;
  for (const Sample& s : samples) {
    if (s.delta > sc.d1 * (1 + 1e-12)) past = true;
    (past ? min_second : min_first) = std::min(past ? min_second : min_first, s.f.force);
  }
  const double f_scale = sc.r2.load(sc.d2);
  // f_min = -(3/2) pi dgamma sqrt(R* delta_p), total force (f0 included); delta_min is a sample.
  const double fmin1 = -1.5 * kPi * p.dgamma * std::sqrt(p.r_star * sc.r1.dp);
  const double fmin2 = -1.5 * kPi * p.dgamma * std::sqrt(p.r_star * sc.r2.dp);
  EXPECT_NEAR(min_first, fmin1, 1e-11 * f_scale);
  EXPECT_NEAR(min_second, fmin2, 1e-11 * f_scale);
  EXPECT_LT(fmin2, fmin1);  // a larger plastic patch pulls harder
  // Reported constants.
  dmax = sc.d1;
  const EepaForce f = eepa_normal_force(law, sc.da, dmax);
  EXPECT_NEAR(f.f_min, fmin1, 1e-12 * std::fabs(fmin1));
  EXPECT_NEAR(f.k_adh, sc.r1.k_adh, 1e-10 * sc.r1.k_adh);
  EXPECT_NEAR(f.delta_p, sc.r1.dp, 1e-12 * sc.r1.dp);
}

TEST_P(EepaPath, DissipatedEnergyMatchesClosedFormIntegral) {
  const Params p = GetParam();
  const EepaLaw law = law_of(p);
  const Script sc = make_script(p);
  double dmax = 0.0;
  const auto samples = run_path(law, p, sc.segs, 20000, dmax);
  double w_num = 0.0;  // trapezoid of F d delta along the path (work done on the contact)
  for (size_t i = 1; i < samples.size(); ++i) {
    w_num += 0.5 * (samples[i].f.force + samples[i - 1].f.force) *
             (samples[i].delta - samples[i - 1].delta);
  }
  double w_exact = 0.0;
  for (const Segment& s : sc.segs) w_exact += segment_work(p, s);
  EXPECT_GT(w_exact, 0.0);  // a closed path in delta dissipates
  EXPECT_NEAR(w_num, w_exact, 1e-6 * w_exact);
  // The dissipation is a sizeable part of the work put in on loading.
  const Ref r0 = reference(p, sc.d2);
  EXPECT_GT(w_exact, 0.05 * (r0.g_load(sc.d2) - r0.g_load(sc.ds) - p.f0 * sc.d2));
}

INSTANTIATE_TEST_SUITE_P(
    Exponents, EepaPath,
    ::testing::Values(Params{1e7, 1e-3, 0.5, 1.5, 1.5, 20.0, -1e-4},  // Hertz-like, default
                      Params{1e7, 1e-3, 0.5, 1.0, 1.0, 20.0, -1e-4},  // linear
                      Params{1e7, 1e-3, 0.3, 1.3, 2.5, 20.0, 0.0},    // general, f0 = 0
                      Params{1e7, 1e-3, 0.7, 2.0, 4.0, 2.0, -2e-4},   // upper ranges
                      Params{5e8, 2e-3, 0.4, 1.5, 1.0, 50.0, -1e-3}));

TEST(EepaLaw, MakeLawStiffnesses) {
  Params p;
  EepaLaw law = law_of(p);
  EXPECT_DOUBLE_EQ(law.k1, 4.0 / 3.0 * p.e_star * std::sqrt(p.r_star));
  EXPECT_DOUBLE_EQ(law.k2, law.k1 / (1 - p.lambda_p));
  EXPECT_DOUBLE_EQ(law.plastic_root, std::pow(p.lambda_p, 1 / 1.5));
  EXPECT_TRUE(law.n_is_three_halves);
  EXPECT_TRUE(law.chi_is_three_halves);
  EXPECT_TRUE(law.chi_equals_n);
  EXPECT_EQ(law.r_eff, p.r_star);
  EXPECT_EQ(law.f0, p.f0);
  EXPECT_EQ(law.surface_energy, p.dgamma);
  p.n = 1.0;
  law = law_of(p);
  EXPECT_DOUBLE_EQ(law.k1, 4.0 / 3.0 * p.e_star * p.r_star);
  EXPECT_TRUE(law.n_is_one);
}

TEST(EepaLaw, LoadingStiffnessIsHertzTangent) {
  Params p;
  const EepaLaw law = law_of(p);
  for (double d : {1e-8, 1e-6, 1e-5, 3e-5}) {
    EXPECT_NEAR(eepa_loading_stiffness(law, d), 2 * p.e_star * std::sqrt(p.r_star * d),
                1e-12 * p.e_star * std::sqrt(p.r_star * d));
  }
  EXPECT_EQ(eepa_loading_stiffness(law, 0.0), 0.0);
  EXPECT_EQ(eepa_loading_stiffness(law, -1.0), 0.0);
}

TEST(EepaLaw, BranchStiffnessMatchesFiniteDifference) {
  for (const Params& p : {Params{}, Params{1e7, 1e-3, 0.3, 1.3, 2.5, 20.0, 0.0}}) {
    const EepaLaw law = law_of(p);
    const Script sc = make_script(p);
    const double h = 1e-7 * sc.d1;
    for (double d : {0.5 * sc.d1, sc.r1.dmin * 1.2, sc.r1.dmin * 0.5}) {
      double dm = sc.d1;
      const EepaForce f = eepa_normal_force(law, d, dm);
      const double fd =
          (eepa_normal_force(law, d + h, dm).force - eepa_normal_force(law, d - h, dm).force) /
          (2 * h);
      EXPECT_NEAR(eepa_branch_stiffness(law, d, f), fd, 1e-5 * std::fabs(fd)) << name(f.branch);
    }
    double dm = 0.0;
    const EepaForce f = eepa_normal_force(law, sc.d1, dm);
    EXPECT_EQ(f.branch, EepaBranch::kLoading);
    EXPECT_DOUBLE_EQ(eepa_branch_stiffness(law, sc.d1, f), eepa_loading_stiffness(law, sc.d1));
  }
}

TEST(EepaLaw, FrictionNormalLoadIncludesAdhesion) {
  const Params p;
  const EepaLaw law = law_of(p);
  const Script sc = make_script(p);
  double dm = 0.0;
  const EepaForce load = eepa_normal_force(law, sc.d1, dm);
  // Above delta_min the adhesive term is bounded by the largest pull f0 - f_min.
  EXPECT_NEAR(eepa_friction_normal_load(law, sc.d1, load),
              sc.r1.k1 * std::pow(sc.d1, 1.5) +
                  std::min(sc.r1.k_adh * std::pow(sc.d1, 1.5), sc.r1.f0 - sc.r1.f_min),
              1e-12 * sc.r1.load(sc.d1));
  const EepaForce adh = eepa_normal_force(law, sc.da, dm);
  ASSERT_EQ(adh.branch, EepaBranch::kAdhesive);
  EXPECT_NEAR(eepa_friction_normal_load(law, sc.da, adh), 0.0, 1e-15);
  const double d_u = 0.5 * (sc.r1.dmin + sc.d1);
  const EepaForce un = eepa_normal_force(law, d_u, dm);
  ASSERT_EQ(un.branch, EepaBranch::kUnloading);
  EXPECT_GT(eepa_friction_normal_load(law, d_u, un), un.force - p.f0);
  EXPECT_EQ(eepa_friction_normal_load(law, 0.0, un), 0.0);
}

// The friction (and rolling) load must stay bounded where the adhesive branch is born: just above
// delta_max* = pull_coeff / (lambda_p k2), delta_min -> 0+ and k_adh = (f0 - f_min) / delta_min^chi
// diverges, so the unbounded k_adh delta^chi on the loading/unloading branches was up to 4e5 times
// the normal force (soil-soil set of config/materials.yaml, chi = 3), which drove the energy gain
// of adhesive packs. Bound: N_f <= f_hys - f_min (load measured from the largest pull), N_f >= 0.
TEST(EepaLaw, FrictionNormalLoadStaysBoundedWhereTheAdhesiveBranchAppears) {
  EepaParameters ep;
  ep.plasticity_ratio = 0.5;
  ep.loading_exponent = 1.5;
  ep.adhesion_exponent = 3.0;
  ep.surface_energy = 1.0;
  const double e_star = 2e6 * 1.3 / (2 * (1 - 0.09));  // soil-soil, G = 1e6 Pa, nu = 0.3
  const EepaLaw law = make_eepa_law(ep, e_star, 1.5e-3);
  const double threshold = law.pull_coeff / (law.lambda_p * law.k2);
  for (double x :
       {0.5, 0.99, 1.0 + 1e-9, 1.0 + 1e-6, 1.0 + 1e-3, 1.003, 1.01, 1.05, 1.5, 5.0, 50.0})
    for (double fraction : {1.0, 0.9, 0.75, 0.5, 0.2}) {
      double dmax = 0.0;
      eepa_normal_force(law, x * threshold, dmax);
      const double d = fraction * x * threshold;
      const EepaForce f = eepa_normal_force(law, d, dmax);
      const double nf = eepa_friction_normal_load(law, d, f);
      const double bound = std::max(f.force - f.f_min, 0.0);
      ASSERT_TRUE(std::isfinite(nf));
      EXPECT_LE(nf, bound * (1 + 1e-12) + 1e-18)
          << "delta_max / threshold " << x << ", delta / delta_max " << fraction << ", f_hys "
          << f.force << ", f_min " << f.f_min << ", k_adh " << f.k_adh;
    }
}

// Load to d1 and unload to ~0 in n steps; returns the max |F_unload - F_load| and the net work.
void load_unload(const EepaLaw& law, double d1, int n, double& max_diff, double& work,
                 double& work_in, double& min_force) {
  double dm = 0.0;
  std::vector<double> up(n + 1);
  max_diff = 0.0;
  work = 0.0;
  work_in = 0.0;
  min_force = 1e300;
  double prev_f = 0.0, prev_d = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double d = d1 * (i + 1e-9) / n;
    up[i] = eepa_normal_force(law, d, dm).force;
    if (i > 0) work_in += 0.5 * (up[i] + prev_f) * (d - prev_d);
    prev_f = up[i];
    prev_d = d;
    min_force = std::min(min_force, up[i]);
  }
  work = work_in;
  for (int i = n; i >= 0; --i) {
    const double d = d1 * (i + 1e-9) / n;
    const double f = eepa_normal_force(law, d, dm).force;
    max_diff = std::max(max_diff, std::fabs(f - up[i]));
    if (i < n) work += 0.5 * (f + prev_f) * (d - prev_d);
    prev_f = f;
    prev_d = d;
    min_force = std::min(min_force, f);
  }
}

TEST(EepaLaw, SmallPlasticityIsNearlyElastic) {
  for (double dgamma : {0.0, 20.0}) {
    Params p;
    p.lambda_p = 1e-6;
    p.dgamma = dgamma;
    p.f0 = 0.0;
    const EepaLaw law = law_of(p);
    const double d1 = 0.01 * p.r_star;
    double max_diff, work, work_in, min_force;
    load_unload(law, d1, 20000, max_diff, work, work_in, min_force);
    const double f_peak = law.k1 * std::pow(d1, 1.5);
    EXPECT_LT(max_diff, 1e-5 * f_peak) << "dgamma=" << dgamma;
    EXPECT_LT(std::fabs(work), 1e-5 * work_in) << "dgamma=" << dgamma;
    EXPECT_GT(min_force, -1e-5 * f_peak);
  }
  // lambda_p = 0 exactly: unloading retraces loading (to rounding).
  Params p;
  p.lambda_p = 0.0;
  p.f0 = 0.0;
  const EepaLaw law = law_of(p);
  double max_diff, work, work_in, min_force;
  load_unload(law, 0.01 * p.r_star, 1000, max_diff, work, work_in, min_force);
  EXPECT_LT(max_diff, 1e-14 * law.k1 * std::pow(0.01 * p.r_star, 1.5));
  EXPECT_GE(min_force, 0.0);
}

TEST(EepaLaw, ZeroSurfaceEnergyGivesNoForceBelowF0) {
  for (double f0 : {0.0, -1e-3}) {
    Params p;
    p.dgamma = 0.0;
    p.f0 = f0;
    const EepaLaw law = law_of(p);
    const double d1 = 0.01 * p.r_star;
    const Ref r = reference(p, d1);
    double dm = 0.0;
    double min_force = 1e300;
    // load, unload to ~0, reload, unload again
    for (int leg = 0; leg < 4; ++leg) {
      for (int i = 0; i <= 2000; ++i) {
        const double t = (leg % 2 == 0) ? i / 2000.0 : 1.0 - i / 2000.0;
        const double d = d1 * (t + 1e-9);
        const EepaForce f = eepa_normal_force(law, d, dm);
        min_force = std::min(min_force, f.force);
        EXPECT_EQ(f.k_adh, 0.0);
        EXPECT_EQ(f.f_min, f0);
        if (leg > 0 && d < r.dp * (1 - 1e-9)) {
          EXPECT_EQ(f.force, f0) << "delta=" << d;
          EXPECT_EQ(f.branch, EepaBranch::kAdhesive);
        }
      }
    }
    EXPECT_GE(min_force, f0);
    EXPECT_EQ(min_force, f0);
  }
}

TEST(EepaLaw, LargePullOffConstantSuppressesSurfaceEnergyPull) {
  Params p;
  p.f0 = -1.0;  // much larger than 3/2 pi dgamma a_p
  const EepaLaw law = law_of(p);
  double dm = 0.01 * p.r_star;
  const EepaForce f = eepa_normal_force(law, 1e-3 * dm, dm);
  EXPECT_EQ(f.k_adh, 0.0);
  EXPECT_EQ(f.f_min, p.f0);
  EXPECT_EQ(f.force, p.f0);
}

TEST(EepaLaw, UnreachableFminKeepsUnloadingBranchToZeroOverlap) {
  // Light contact: k2 delta_p^n < f0 - f_min, so delta_min^n <= 0.
  Params p;
  p.dgamma = 200.0;
  const EepaLaw law = law_of(p);
  const double d1 = 1e-4 * p.r_star;
  const Ref r = reference(p, d1);
  ASSERT_LE(r.dp_n + (r.f_min - r.f0) / r.k2, 0.0);
  double dm = d1;
  double min_force = 1e300;
  for (int i = 2000; i >= 1; --i) {
    const double d = d1 * i / 2000.0;
    const EepaForce f = eepa_normal_force(law, d, dm);
    EXPECT_EQ(f.branch, i == 2000 ? EepaBranch::kLoading : EepaBranch::kUnloading);
    EXPECT_NEAR(f.force, i == 2000 ? r.load(d) : r.unload(d),
                1e-12 * (std::fabs(r.f0) + r.k1 * std::pow(d1, 1.5)));
    EXPECT_EQ(f.k_adh, 0.0);
    EXPECT_NEAR(f.f_min, r.f0 - r.k2 * r.dp_n, 1e-15);
    min_force = std::min(min_force, f.force);
  }
  EXPECT_GT(min_force, r.f0 - r.k2 * r.dp_n);
  EXPECT_NEAR(min_force, r.f0 - r.k2 * r.dp_n, 1e-3 * r.k2 * r.dp_n);
}

TEST(EepaLaw, HistoryRisesOnlyOnLoading) {
  const Params p;
  const EepaLaw law = law_of(p);
  double dm = 0.0;
  eepa_normal_force(law, 1e-5, dm);
  EXPECT_EQ(dm, 1e-5);
  eepa_normal_force(law, 5e-6, dm);
  EXPECT_EQ(dm, 1e-5);
  eepa_normal_force(law, 1e-7, dm);  // adhesive branch
  EXPECT_EQ(dm, 1e-5);
  const EepaForce f = eepa_normal_force(law, 1e-5, dm);  // back at the maximum
  EXPECT_EQ(f.branch, EepaBranch::kLoading);
  eepa_normal_force(law, 2e-5, dm);
  EXPECT_EQ(dm, 2e-5);
}

bool finite(const EepaForce& f) {
  return std::isfinite(f.force) && std::isfinite(f.k_adh) && std::isfinite(f.f_min) &&
         std::isfinite(f.delta_p);
}

TEST(EepaLaw, InvalidInputsGiveFiniteNumbers) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<EepaParameters> params;
  for (double lp : {nan, -0.5, 0.0, 0.5, 1.0, 2.0, inf}) {
    for (double n : {nan, 0.0, 1.5, 3.0}) {
      for (double dg : {nan, -1.0, 0.0, 20.0, inf}) {
        EepaParameters e;
        e.plasticity_ratio = lp;
        e.loading_exponent = n;
        e.adhesion_exponent = (lp == 0.5) ? nan : (n == 3.0 ? 0.0 : 1.5);
        e.surface_energy = dg;
        e.pull_off_force = (dg == 20.0) ? 1.0 : (dg == inf ? -inf : -1e-4);
        params.push_back(e);
      }
    }
  }
  int evaluated = 0;
  for (const EepaParameters& e : params) {
    for (double es : {nan, -1.0, 0.0, 1e7, inf}) {
      for (double rs : {nan, 0.0, 1e-3, inf}) {
        const EepaLaw law = make_eepa_law(e, es, rs);
        ASSERT_TRUE(std::isfinite(law.k1) && std::isfinite(law.k2) && std::isfinite(law.f0) &&
                    std::isfinite(law.pull_coeff) && std::isfinite(law.plastic_root));
        for (double dmax0 : {nan, -1.0, 0.0, 1e-5, 1.0, inf}) {
          for (double d : {nan, -inf, -1.0, 0.0, 1e-300, 1e-9, 1e-6, 1e-5, 1e-3, 1.0, inf}) {
            double dm = dmax0;
            const EepaForce f = eepa_normal_force(law, d, dm);
            ASSERT_TRUE(finite(f)) << "d=" << d << " dmax=" << dmax0;
            ASSERT_TRUE(std::isfinite(dm));
            ASSERT_TRUE(std::isfinite(eepa_loading_stiffness(law, d)));
            ASSERT_TRUE(std::isfinite(eepa_branch_stiffness(law, d, f)));
            ASSERT_TRUE(std::isfinite(eepa_friction_normal_load(law, d, f)));
            ++evaluated;
          }
        }
      }
    }
  }
  EXPECT_GT(evaluated, 100000);
}

TEST(EepaLaw, CornerCasesSpecificValues) {
  const Params p;
  const EepaLaw law = law_of(p);
  double dm = 0.0;
  // Virgin contact (delta_max = 0): loading.
  EepaForce f = eepa_normal_force(law, 1e-6, dm);
  EXPECT_EQ(f.branch, EepaBranch::kLoading);
  EXPECT_NEAR(f.force, p.f0 + law.k1 * std::pow(1e-6, 1.5), 1e-18);
  // NaN overlap: no contact, history cleared.
  dm = 1e-5;
  f = eepa_normal_force(law, std::numeric_limits<double>::quiet_NaN(), dm);
  EXPECT_EQ(f.force, 0.0);
  EXPECT_EQ(dm, 0.0);
  // NaN history: treated as virgin.
  dm = std::numeric_limits<double>::quiet_NaN();
  f = eepa_normal_force(law, 1e-6, dm);
  EXPECT_EQ(f.branch, EepaBranch::kLoading);
  EXPECT_EQ(dm, 1e-6);
  // Zero modulus: k1 = k2 = 0, force f0 while in contact.
  const EepaLaw zero = make_eepa_law(to_parameters(p), 0.0, p.r_star);
  dm = 0.0;
  EXPECT_EQ(eepa_normal_force(zero, 1e-5, dm).force, p.f0);
  EXPECT_EQ(eepa_normal_force(zero, 1e-6, dm).force, p.f0);
  // Plasticity ratio 1 is clamped: k2 finite, large.
  EepaParameters e = to_parameters(p);
  e.plasticity_ratio = 1.0;
  const EepaLaw stiff = make_eepa_law(e, p.e_star, p.r_star);
  EXPECT_TRUE(std::isfinite(stiff.k2));
  EXPECT_GT(stiff.k2, 1e6 * stiff.k1);
}

// ---- The Coulomb and rolling load of the repository's pairs: the header's table ----

// An EEPA pair of config/materials.yaml as contact_law.cpp builds it, for R* of the default
// scenario's soil spheres (config/scenario_default.yaml): soil-soil two equal spheres,
// R* = r / 2; soil-steel sphere-wall, R* = r.
struct RepositoryPair {
  std::string name;
  EepaLaw law;
  Params p;  // the same constants, for the closed forms
};

std::vector<RepositoryPair> repository_pairs() {
  const std::string root = VP_SOURCE_DIR;
  const sowing::Scenario s = sowing::load_scenario_file(root + "/config/scenario_default.yaml");
  const MaterialTable t = load_materials_file(s.materials_file);
  const double r = s.soil_bin.particle_radius;
  auto pair = [&](const std::string& name, int a, int b, double r_eff) {
    const PairCoefficients c = make_pair_coefficients(t.material(a), t.material(b), t.pair(a, b));
    EXPECT_EQ(c.model, ContactModel::kEepa) << name;
    const Params p{c.youngs_eff,
                   r_eff,
                   c.eepa.plasticity_ratio,
                   c.eepa.loading_exponent,
                   c.eepa.adhesion_exponent,
                   c.eepa.surface_energy,
                   c.eepa.pull_off_force};
    return RepositoryPair{name, make_eepa_law(c.eepa, c.youngs_eff, r_eff), p};
  };
  const int soil = t.index("soil"), steel = t.index("steel");
  return {pair("soil-soil", soil, soil, 0.5 * r), pair("soil-steel", soil, steel, r)};
}

// A row of the table: a contact at f_hys = `now`, on the virgin loading branch (peak == now) or
// unloaded from f_hys = `peak` (unloading branch).
struct LoadRow {
  std::string pair, path;
  std::vector<double> values;  // f_hys N, delta m, k_adh N/m^chi, f_min N, N_f, literal, ratio
};

LoadRow load_row(const RepositoryPair& rp, double peak, double now) {
  const EepaLaw& law = rp.law;
  const double d_max = std::pow((peak - law.f0) / law.k1, 1.0 / law.n);
  double dm = 0.0;
  EepaForce f = eepa_normal_force(law, d_max, dm);
  double d = d_max;
  if (now < peak) {
    d = std::pow((now - law.f0) / law.k2 + law.lambda_p * std::pow(d_max, law.n), 1.0 / law.n);
    f = eepa_normal_force(law, d, dm);
  }
  EXPECT_EQ(f.branch, now < peak ? EepaBranch::kUnloading : EepaBranch::kLoading);
  EXPECT_NEAR(f.force, now, 1e-9 * now);
  // The literal formula of the design, |f_hys - f0 + k_adh delta^chi|, with k_adh from the
  // closed form (0 where the unloading branch never reaches f_min).
  const Ref ref = reference(rp.p, d_max);
  EXPECT_NEAR(f.k_adh, ref.k_adh, 1e-9 * ref.k_adh);
  const double literal = std::fabs(f.force - ref.f0 + ref.k_adh * std::pow(d, ref.chi));
  const double bounded = eepa_friction_normal_load(law, d, f);
  return {rp.name,
          now < peak ? "unload" : "load",
          {f.force, d, f.k_adh, f.f_min, bounded, literal, literal / bounded}};
}

std::string format_row(const LoadRow& r) {
  char buf[160];
  int n = std::snprintf(buf, sizeof buf, "%-10s %-6s", r.pair.c_str(), r.path.c_str());
  for (double v : r.values) n += std::snprintf(buf + n, sizeof buf - n, " %10.3e", v);
  return buf;
}

// The rows of the header's table: "//   <pair> <load|unload> <seven numbers>".
std::vector<LoadRow> header_rows() {
  std::ifstream in(std::string(VP_SOURCE_DIR) +
                   "/include/virtual_planter/dem/eepa_normal_force.hpp");
  EXPECT_TRUE(in.good());
  std::vector<LoadRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string slashes;
    LoadRow r;
    if (!(s >> slashes >> r.pair >> r.path) || slashes != "//" ||
        (r.pair != "soil-soil" && r.pair != "soil-steel") ||
        (r.path != "load" && r.path != "unload"))
      continue;
    double v;
    while (s >> v) r.values.push_back(v);
    rows.push_back(r);
  }
  return rows;
}

// The friction and rolling load N_f of the code (bounded, f_hys - f_min) against the design's
// literal |f_hys - f0 + k_adh delta^chi| for the soil-soil and soil-steel pairs of
// config/materials.yaml, at f_hys = 1 N, 0.1 N, 10 mN, 1 mN, just above the load where the
// adhesive branch is born (delta_max = 1.01 delta*) and below it (0.1 mN), and unloaded from
// 10 mN to 5 mN. The table is printed, and the header's copy must agree to 1e-3.
TEST(EepaLaw, FrictionLoadOfTheRepositoryPairsIsTheHeaderTable) {
  std::vector<LoadRow> rows;
  for (const RepositoryPair& rp : repository_pairs()) {
    const EepaLaw& law = rp.law;
    ASSERT_EQ(law.n, 1.5);  // delta* below is for n = 3/2 and f0 = 0
    ASSERT_EQ(law.f0, 0.0);
    // The adhesive branch exists for delta_max > delta* = pull_coeff / (lambda_p k2).
    const double d_star = law.pull_coeff / (law.lambda_p * law.k2);
    const double at_birth = law.k1 * std::pow(1.01 * d_star, 1.5);
    const std::size_t first = rows.size();
    for (double f : {1.0, 0.1, 0.01, 1e-3, at_birth, 1e-4}) rows.push_back(load_row(rp, f, f));
    rows.push_back(load_row(rp, 0.01, 0.005));
    const auto ratio = [&](std::size_t k) { return rows[first + k].values[6]; };
    // Heavy contacts: the two agree (the pull is small against the load); the literal load
    // grows without bound towards delta*, N_f stays f_hys - f_min.
    EXPECT_GT(ratio(0), 1.0);
    EXPECT_LT(ratio(0), 1.02);
    for (std::size_t k = 1; k < 5; ++k) EXPECT_GT(ratio(k), ratio(k - 1)) << rp.name << " " << k;
    EXPECT_GT(ratio(4), 1e3);
    for (std::size_t k = 0; k < 7; ++k) {
      const std::vector<double>& v = rows[first + k].values;
      EXPECT_NEAR(v[4], v[0] - v[3], 1e-12 * v[4]);
    }
    // Below delta* (no adhesive branch) the literal load is f_hys, N_f is f_hys - f_min with the
    // pull reached, f0 - k2 delta_p^n: f_hys / (1 - lambda_p) on virgin loading.
    const std::vector<double>& light = rows[first + 5].values;
    EXPECT_EQ(light[2], 0.0);
    EXPECT_NEAR(light[5], light[0], 1e-12 * light[0]);
    EXPECT_NEAR(light[4], light[0] / (1.0 - law.lambda_p), 1e-9 * light[0]);
  }
  std::printf("EEPA friction/rolling load N_f, code (bounded) against the literal formula:\n");
  std::printf("%-10s %-6s %10s %10s %10s %10s %10s %10s %10s\n", "pair", "path", "f_hys N",
              "delta m", "k_adh", "f_min N", "N_f N", "literal N", "ratio");
  for (const LoadRow& r : rows) std::printf("%s\n", format_row(r).c_str());

  const std::vector<LoadRow> header = header_rows();
  ASSERT_EQ(header.size(), rows.size()) << "rows of the table in eepa_normal_force.hpp";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(header[i].pair, rows[i].pair) << "row " << i;
    EXPECT_EQ(header[i].path, rows[i].path) << "row " << i;
    ASSERT_EQ(header[i].values.size(), rows[i].values.size()) << "row " << i;
    for (std::size_t j = 0; j < rows[i].values.size(); ++j)
      EXPECT_NEAR(header[i].values[j], rows[i].values[j], 1e-3 * std::fabs(rows[i].values[j]))
          << "row " << i << ", column " << j << ": the code gives " << format_row(rows[i]);
  }
}

}  // namespace
}  // namespace vp::dem
