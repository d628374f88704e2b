// Edinburgh Elasto-Plastic Adhesion (EEPA) normal force law, as a pure function of the overlap and
// one history value (the largest overlap of the contact so far). SI units throughout.
//
// ----------------------------------------------------------------------------------------------
// Sources
// ----------------------------------------------------------------------------------------------
//  [T14]  S.C. Thakur, J.P. Morrissey, J. Sun, J.F. Chen, J.Y. Ooi, "Micromechanical analysis of
//         cohesive granular materials using the discrete element method with an adhesive
//         elasto-plastic contact model", Granular Matter 16 (2014) 383-400,
//         doi:10.1007/s10035-014-0506-4. (Paper text not available to us; its equations are taken
//         as transcribed in ../shared/design.md, section Physics, EEPA, and cross-checked against
//         [LIG] and [PFC].)
//  [M13]  J.P. Morrissey, "Discrete element modelling of iron ore fines to include the effects of
//         moisture and fines", PhD thesis, University of Edinburgh, 2013 (origin of the model).
//  [LIG]  LIGGGHTS-PUBLIC, src/normal_model_edinburgh.h (contributors R. Mohanty, University of
//         Edinburgh / P&G, and T.M. Zorec), github.com/CFDEMproject/LIGGGHTS-PUBLIC, commit
//         84ba3d76. An open implementation of the same model by the Edinburgh group.
//  [PFC]  Itasca PFC 7 "Edinburgh-Elasto-Plastic-Adhesive (EEPA) contact model" manual and its
//         property list (docs.itascacg.com/pfc700/common/contactmodel/eepa/doc/manual/): the model
//         is an extension of the Walton & Braun (1986) hysteretic model; properties lu_exp (n,
//         default 1.5), adh_exp (chi, default 1.5), plas_ratio (lambda_p, default 0.5), surf_adh
//         (effective surface energy), pull_off (f0), overlap_max (history), ks_fac (shear
//         stiffness factor).
//  [EDEM] Altair EDEM Creator help: "The EEPA Parameter Estimator Model" (critical time step from
//         k2, the unloading/reloading stiffness) and "Hertz-Mindlin (no slip)"
//         (F = 4/3 E* sqrt(R*) delta^(3/2), 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j,
//         1/R* = 1/R_i + 1/R_j). EDEM's own EEPA theory page was not retrievable here, so
//         nothing below is quoted from it; where EDEM is named for a formula not listed above
//         (the damping form), that formula is EDEM's well-known Hertz-Mindlin one, from memory.
//
// ----------------------------------------------------------------------------------------------
// Equations used (delta = overlap > 0, f positive = repulsive)
// ----------------------------------------------------------------------------------------------
//  Stiffnesses ([T14]; [LIG] uses the same k1 for n != 1 and k2 = k1 * kn2k1):
//      k1 = (4/3) E* R*^(2 - n)            (= (4/3) E* sqrt(R*) for n = 3/2, Hertz)
//      k2 = k1 / (1 - lambda_p)            (lambda_p = 1 - k1/k2, the contact plasticity ratio)
//    For n != 3/2 the Hertz prefactor (4/3) E* sqrt(R*) has the wrong units; we write Hertz in
//    the dimensionless form f / (E* R*^2) = (4/3) (delta/R*)^n, which is exact Hertz for n = 3/2
//    and dimensionally consistent for every n ((4/3) E* R* for the linear n = 1 case). [LIG] keeps
//    (4/3) E* sqrt(R*) for every n != 1 and uses 2 E* R* for n = 1; a calibrated model absorbs
//    the difference. Callers wanting another k1 may edit EepaLaw::k1/k2 and call
//    finalize_eepa_law().
//
//  History: delta_max, the largest overlap so far (the only state). Plastic overlap
//      delta_p = lambda_p^(1/n) delta_max,   so   delta_p^n = lambda_p delta_max^n.
//    delta_max (hence delta_p) grows only on the loading branch, as in [T14] and the design.
//
//  Branches ([T14], [LIG], the design):
//      loading     f = f0 + k1 delta^n                  if k2 (delta^n - delta_p^n) >= k1 delta^n
//      unloading   f = f0 + k2 (delta^n - delta_p^n)    if k1 delta^n > k2(..) > -k_adh delta^chi
//      adhesive    f = f0 - k_adh delta^chi             if k2 (delta^n - delta_p^n) <= -k_adh
//      delta^chi
//    Because k2 - k1 = lambda_p k2, the loading test is exactly delta >= delta_max, and because
//    k2 (delta^n - delta_p^n) + k_adh delta^chi increases with delta, the adhesive test is exactly
//    delta < delta_min (below). The code branches on overlaps, which is cheaper and free of
//    round-off flicker; the values agree with the force tests above.
//
//  Adhesion (JKR-like largest pull, [T14] / design; [LIG] the same 3/2 pi dgamma a):
//      a_p   = sqrt(R* delta_p)                (Hertz contact radius at the plastic overlap)
//      f_min = -(3/2) pi dgamma a_p            (the largest pull, total force, f0 included)
//      delta_min^n = delta_p^n + (f_min - f0) / k2     (unloading branch reaches f_min there)
//      k_adh = (f0 - f_min) / delta_min^chi            (adhesive branch meets it at f_min)
//    Choices that differ from [LIG], with reasons:
//     * [LIG] takes a as the geometric sphere-sphere intersection radius at delta_p (about
//       sqrt(2 R* delta_p) for equal spheres, i.e. sqrt(2) larger) and adds f0 on top of
//       f_min (largest pull f0 - 3/2 pi dgamma a). We keep the design's/[T14]'s total f_min with
//       the Hertz radius: it is defined the same way for sphere-sphere and sphere-wall (R* = R),
//       scales like the Hertz k1, and needs no radii beyond R*. With f0 = 0 the two conventions
//       differ only by the sqrt(2), which calibration of dgamma absorbs.
//     * [LIG] caps the pull at half the elastic recovery (f_min_lim = 0.5 k2 delta_p^n, with an
//       inconsistent delta_min = 0.5 delta_p). We use the exact corner cases below instead.
//     * On the adhesive branch [LIG] moves delta_max so that reloading from the adhesive branch
//       follows a new k2 line through the current point. With delta_max as the only history and
//       k_adh a function of delta_p, that would make k_adh (and the force) jump; here the
//       adhesive branch is reversible and reloading from it retraces it up to delta_min and then
//       the unloading branch (the design: delta_p is updated on the loading branch only).
//
//  Corner cases (no NaN, no division by zero, documented in EepaForce as returned):
//     * delta <= 0, NaN or infinite: no contact, force 0, delta_max reset to 0 (the contact is
//     over; a new
//       contact starts virgin, like [LIG]'s surfacesClose). The force jumps from about f0 to 0
//       at separation: that is the model (f0 is a constant pull while in contact).
//     * delta_max <= 0, NaN or infinite on entry: treated as a virgin contact (delta_max = delta).
//     * f_min >= f0 (dgamma = 0, or a constant pull-off larger than the surface-energy pull):
//       no adhesive pull beyond f0: k_adh = 0, delta_min = delta_p, f_min = f0; below delta_p
//       the force is f0 (branch kAdhesive with k_adh = 0). With f0 = 0 the force is never < 0.
//     * delta_min^n <= 0 (the unloading branch is still above f_min at delta = 0; happens for
//       light contacts since k2 delta_p^n ~ delta_max^n falls faster than a_p ~ delta_max^(1/2)):
//       the unloading branch applies down to delta -> 0, the adhesive branch never does; k_adh = 0
//       and f_min reports the pull actually reached, f0 - k2 delta_p^n.
//     * lambda_p <= 0: k2 = k1, delta_p = 0, purely elastic (unloading equals loading); lambda_p
//       is clamped to [0, 1 - 1e-9] so k2 stays finite. n is clamped to [1, 2], chi to [1, 5]
//       (the ranges of EepaParameters), f0 to <= 0, dgamma to >= 0; non-finite or non-positive
//       E* or R* give k1 = 0 (force f0 while in contact). The config loader rejects such values
//       before they get here; the clamps only guarantee finite numbers.
//
// ----------------------------------------------------------------------------------------------
// For the contact kernel (recommendations; not computed by eepa_normal_force)
// ----------------------------------------------------------------------------------------------
//  Normal damping: viscous, from the restitution coefficient e on the k1-based tangent stiffness,
//  as in EDEM's Hertz-Mindlin and the design ("damping from the restitution coefficient on k1"):
//      f_d = -2 sqrt(5/6) beta sqrt(S_n m*) v_n,  beta = ln e / sqrt(ln^2 e + pi^2),
//      S_n = n k1 delta^(n-1)  (= 2 E* sqrt(R* delta) for n = 3/2; = k1 for n = 1),
//  on every branch (loading, unloading, adhesive): eepa_loading_stiffness(). Using the steeper
//  branch tangent n k2 delta^(n-1) on unloading would make the dashpot jump at every branch
//  switch and would change the calibrated restitution; the EEPA hysteresis already dissipates on
//  unloading. (LIGGGHTS [LIG] uses a constant gamma_n = sqrt(4 m* k1 / (1 + (pi/ln e)^2)) with
//  k1 in N/m^1.5, which is dimensionally inconsistent for n = 3/2; we do not follow it.)
//  Time step: the stiffest branch is unloading/reloading, S = n k2 delta^(n-1) =
//  S_n / (1 - lambda_p); size the critical time step on k2 ([EDEM] parameter estimator does).
//  eepa_branch_stiffness() gives the tangent of the active branch.
//
//  Tangential stiffness: k_t = m_t * S_n with m_t = EepaParameters::tangential_stiffness_multiplier
//  in (0, 1] and S_n the same k1-based tangent as above (for n = 1 this is m_t k1, [T14]'s linear
//  definition; [PFC] calls m_t "ks_fac"). For n = 3/2 Mindlin's 8 G* sqrt(R* delta) is
//  4 G*/E* (about 0.8 for nu = 0.3) times S_n, so m_t ~ 0.8 reproduces Hertz-Mindlin; [LIG] uses
//  8 G* sqrt(R* delta) directly.
//
//  Coulomb limit with adhesion (the friction and rolling load; for a user comparing with EDEM):
//    The tangential force is limited by |f_t| <= mu N_f and the rolling torque is built on the
//    same N_f (contact_law.hpp), the normal load of the contact measured from its largest pull
//    (eepa_friction_normal_load()):
//      N_f = f_hys - f_min     on the loading and unloading branches (delta > delta_min)
//      N_f = 0                 on the adhesive branch (delta <= delta_min: at its tensile limit)
//    JKR-type: friction sees the load plus the pull-off, the force that tears the contact open.
//    N_f is continuous in delta (0 at delta_min) and in delta_max, and never above
//    f_hys - f_min; the damping force is not part of it. Where the unloading branch never reaches
//    the surface-energy pull (no adhesive branch, delta_max <= delta*, below), f_min is the pull
//    actually reached, f0 - k2 delta_p^n, so that N_f = (f_hys - f0) / (1 - lambda_p) on virgin
//    loading. As coded: N_f = |f_hys - f0 + min(k_adh delta^chi, f0 - f_min)| (k_adh > 0), and
//    |f_hys - f_min| where k_adh = 0.
//
//    The design (../shared/design.md, after [T14]) writes the literal
//      N_f = |f_hys - f0 + k_adh delta^chi|
//    which is ours on the adhesive branch, but on the loading and unloading branches extrapolates
//    the adhesive branch beyond delta_min: its term is (f0 - f_min) (delta / delta_min)^chi. It
//    diverges for light contacts: with f0 = 0 and n = 3/2 the adhesive branch is born at
//    delta_max = delta* = pull_coeff / (lambda_p k2), where delta_min = 0, and just above delta*
//    k_adh = (f0 - f_min) / delta_min^chi is unbounded. With chi = 3 (config/materials.yaml)
//    that load reached 4e5 times f_hys in a settling bed (77 N against 2e-4 N at delta_max =
//    1.97 um), and the friction and rolling torque on it pumped energy into adhesive packs (a
//    kinetic energy of 4e8 J). Hence the bound.
//
//    How far the two depart: config/materials.yaml's EEPA pairs (f0 = 0, n = 3/2, chi = 3) for
//    the soil spheres of config/scenario_default.yaml (r = 4 mm). soil-soil: two spheres,
//    R* = 2 mm, E* = 1.429 MPa, lambda_p = 0.5, dgamma = 1 J/m^2, delta* = 1.964 um (f_hys =
//    0.234 mN); soil-steel: sphere-wall, R* = 4 mm, E* = 2.857 MPa, lambda_p = 0.6,
//    dgamma = 1.82 J/m^2, delta* = 1.266 um (0.343 mN). Rows: virgin loading ("load") to f_hys
//    = 1 N, 0.1 N, 10 mN, 1 mN, to delta_max = 1.01 delta* (just above the adhesive branch's
//    birth) and to 0.1 mN (below it); loaded to 10 mN and unloaded ("unload") to f_hys = 5 mN.
//    k_adh in N/m^3; N_f ours, literal the design's, ratio = literal / N_f.
//    test_eepa_normal_force.cpp computes this table and fails when it and these rows differ by
//    more than 1e-3.
//
//   pair       path      f_hys N    delta m      k_adh    f_min N      N_f N  literal N      ratio
//   soil-soil  load    1.000e+00  5.165e-04  1.112e+08 -3.802e-03  1.004e+00  1.015e+00  1.011e+00
//   soil-soil  load    1.000e-01  1.113e-04  5.307e+09 -1.765e-03  1.018e-01  1.073e-01  1.055e+00
//   soil-soil  load    1.000e-02  2.398e-05  2.820e+11 -8.190e-04  1.082e-02  1.389e-02  1.284e+00
//   soil-soil  load    1.000e-03  5.165e-06  2.872e+13 -3.802e-04  1.380e-03  4.958e-03  3.592e+00
//   soil-soil  load    2.379e-04  1.983e-06  1.232e+18 -2.356e-04  4.735e-04  9.612e+00  2.030e+04
//   soil-soil  load    1.000e-04  1.113e-06  0.000e+00 -1.000e-04  2.000e-04  1.000e-04  5.000e-01
//   soil-soil  unload  5.000e-03  1.979e-05  2.820e+11 -8.190e-04  5.819e-03  7.186e-03  1.235e+00
//   soil-steel load    1.000e+00  2.583e-04  1.197e+09 -7.352e-03  1.007e+00  1.021e+00  1.013e+00
//   soil-steel load    1.000e-01  5.564e-05  5.762e+10 -3.413e-03  1.034e-01  1.099e-01  1.063e+00
//   soil-steel load    1.000e-02  1.199e-05  3.193e+12 -1.584e-03  1.158e-02  1.550e-02  1.338e+00
//   soil-steel load    1.000e-03  2.583e-06  4.561e+14 -7.352e-04  1.735e-03  8.857e-03  5.104e+00
//   soil-steel load    3.483e-04  1.279e-06  7.013e+18 -5.173e-04  8.656e-04  1.466e+01  1.693e+04
//   soil-steel load    1.000e-04  5.564e-07  0.000e+00 -1.500e-04  2.500e-04  1.000e-04  4.000e-01
//   soil-steel unload  5.000e-03  1.033e-05  3.193e+12 -1.584e-03  6.584e-03  8.520e-03  1.294e+00
//
//    What it means for calibrated friction numbers: the load-bearing contacts of a bed carry
//    10 mN and more (one 4 mm soil sphere weighs 6.8 mN; 0.1 m down the overburden puts about
//    0.1 N on each sphere). There the two loads differ by 1 to 6 % (0.1 to 1 N) and by 28 to 34 %
//    (10 mN), so mu and mu_r calibrated with this code (vp_virtual_test) mean nearly what they
//    would with the literal form. Light contacts part: 3.6 to 5.1 times at 1 mN, without bound
//    just above delta*, and 0.5 (soil-soil) or 0.4 (soil-steel) times below delta*, where ours
//    counts the pull reached and the literal form none. Unloading keeps the departure of the
//    largest load (unloaded from 10 mN to 5 mN: 1.24 and 1.29, near the 1.28 and 1.34 of 10 mN),
//    as f_min and k_adh follow delta_max. Calibrated mu and mu_r are therefore effective values
//    for this N_f: the same numbers in a code with the literal form give contacts of a few mN (a
//    slip-test layer, the surface and toe of a heap, the grains a tool brushes) more friction and
//    rolling resistance, without bound near delta*, and the lightest ones less;
//    recalibrate there rather than copy them, above all from the slip and repose tests, which
//    light contacts dominate. Which form EDEM uses we could not check (its EEPA theory page was
//    not retrievable, [EDEM]); [LIG] uses a third, mu |F_n| with the total normal force (damping
//    included), which vanishes where the net normal force crosses zero even under strong
//    adhesion.
#pragma once

#include "virtual_planter/dem/material.hpp"

namespace vp::dem {

enum class EepaBranch { kLoading, kUnloading, kAdhesive };

// Per pair and radius: the primary constants, then values precomputed by finalize_eepa_law().
struct EepaLaw {
  double k1 = 0.0;              // loading stiffness, N/m^n
  double k2 = 0.0;              // unloading/reloading stiffness, N/m^n
  double n = 1.5;               // loading/unloading exponent, 1
  double chi = 1.5;             // adhesive branch exponent, 1
  double lambda_p = 0.0;        // plasticity ratio, 1
  double f0 = 0.0;              // constant pull-off force, N (<= 0)
  double surface_energy = 0.0;  // delta_gamma, J/m^2 (>= 0)
  double r_eff = 0.0;           // R*, m

  // Precomputed by finalize_eepa_law(); call it again after editing any field above.
  double plastic_root = 0.0;  // lambda_p^(1/n): delta_p = plastic_root * delta_max
  // (3/2) pi dgamma sqrt(R* lambda_p^(1/n)), so that -f_min = pull_coeff sqrt(delta_max).
  double pull_coeff = 0.0;
  double inv_n = 1.0 / 1.5;
  bool n_is_three_halves = true;  // delta^n as delta*sqrt(delta), delta^(1/n) as cbrt(delta^2)
  bool n_is_one = false;
  bool chi_is_three_halves = true;  // delta^chi as delta*sqrt(delta)
  bool chi_is_one = false;
  bool chi_equals_n = true;  // delta_min^chi = delta_min^n: k_adh without a root
};

// Result of one evaluation. k_adh, f_min and delta_p describe the branches for the current
// delta_max (they are reported on every branch; see the corner cases above).
struct EepaForce {
  double force = 0.0;  // N, positive = repulsive; the hysteretic force f_hys (no damping)
  EepaBranch branch = EepaBranch::kLoading;
  double k_adh = 0.0;    // N/m^chi, >= 0
  double f_min = 0.0;    // N, the largest pull of the current unloading path (<= f0 <= 0)
  double delta_p = 0.0;  // m, plastic overlap lambda_p^(1/n) delta_max
};

// Clamps the primary fields into their valid ranges and fills the precomputed ones.
void finalize_eepa_law(EepaLaw& law);

// k1 = (4/3) E* R*^(2-n), k2 = k1 / (1 - lambda_p); see the header comment. effective_modulus is
// E* (Pa), effective_radius R* (m; the sphere radius for a sphere-wall contact).
EepaLaw make_eepa_law(const EepaParameters& p, double effective_modulus, double effective_radius);

// The hysteretic normal force at overlap delta (m). delta_max is the contact's history (largest
// overlap so far, m; 0 for a new contact) and is updated in place: raised on the loading branch,
// reset to 0 when delta <= 0 or non-finite. No allocation, no exceptions; finite results for any
// law and history and any finite delta of physical size (delta^n must not overflow).
EepaForce eepa_normal_force(const EepaLaw& law, double delta, double& delta_max);

// S_n = n k1 delta^(n-1) (N/m): the k1-based tangent stiffness recommended above for the viscous
// damping and, times the multiplier, the tangential stiffness. 2 E* sqrt(R* delta) for n = 3/2.
// 0 for delta <= 0 or non-finite.
double eepa_loading_stiffness(const EepaLaw& law, double delta);

// d f_hys / d delta on the branch reported in f (N/m): n k1 delta^(n-1), n k2 delta^(n-1), or
// -chi k_adh delta^(chi-1). 0 for delta <= 0.
double eepa_branch_stiffness(const EepaLaw& law, double delta, const EepaForce& f);

// N_f = |f_hys - f0 + min(k_adh delta^chi, f0 - f_min)| (N; |f_hys - f_min| where k_adh = 0), the
// normal load for the Coulomb limit mu * N_f and the rolling torque; bounded by f_hys - f_min (see
// the header comment). 0 for delta <= 0 or non-finite.
double eepa_friction_normal_load(const EepaLaw& law, double delta, const EepaForce& f);

}  // namespace vp::dem
