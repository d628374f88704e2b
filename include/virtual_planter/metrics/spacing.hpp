// Longitudinal spacing of seeds along the row and its uniformity (m; indices in %).
//
// From the seeds' x positions, sorted: the N = n - 1 spacings s_i between neighbours, then
//   mean  s_bar = sum s_i / N,   sd = sqrt(sum (s_i - s_bar)^2 / (N - 1))   (sample SD),
//   coefficient of variation CV = 100 sd / s_bar,
//   uniformity (the study's figure, ../shared/reference_study.md "sowing uniformity": the mean
//   and the SD of the spacing combined as a ratio) U = 100 (1 - sd / s_bar) = 100 - CV,
// and against the target spacing x_ref (Kachman and Smith 1995, "Alternative measures of
// accuracy in plant spacing for planters using single seed metering", Trans. ASAE 38(2);
// ISO 7256-1:1984):
//   multiples index  D = 100 n1 / N,  n1 = #{s_i <= 0.5 x_ref}
//   miss index       M = 100 n2 / N,  n2 = #{s_i > 1.5 x_ref}
//   quality of feed  A = 100 - D - M
//   precision        C = 100 s2 / x_ref, s2 the sample SD of the spacings in (0.5, 1.5] x_ref
// `valid` is false, with `note` saying why, for fewer than two seeds (no spacing); the SD,
// CV, uniformity and precision need two spacings (two in the precision band), else they are
// NaN and `note` says so. Non-finite positions are refused (std::invalid_argument).
#pragma once

#include <string>
#include <vector>

namespace vp::metrics {

struct SpacingStats {
  int seeds = 0;
  int spacings = 0;
  double target = 0.0;           // x_ref, m
  double mean = 0.0;             // m
  double sd = 0.0;               // m
  double cv = 0.0;               // %
  double uniformity = 0.0;       // %
  double multiples = 0.0;        // %
  double misses = 0.0;           // %
  double quality_of_feed = 0.0;  // %
  double precision = 0.0;        // %
  std::vector<double> values;    // the spacings, m, in row order
  bool valid = false;
  std::string note;
};

// x: the seeds' longitudinal positions (any order), m; target x_ref > 0, m.
SpacingStats spacing_stats(std::vector<double> x, double target);

}  // namespace vp::metrics
