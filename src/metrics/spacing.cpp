#include "virtual_planter/metrics/spacing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vp::metrics {

namespace {

// Sample standard deviation (n - 1); NaN for fewer than two values.
double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

SpacingStats spacing_stats(std::vector<double> x, double target) {
  if (!(target > 0.0) || !std::isfinite(target))
    throw std::invalid_argument("spacing: the target spacing must be a positive number of m");
  for (double v : x)
    if (!std::isfinite(v)) throw std::invalid_argument("spacing: a seed position is not finite");
  SpacingStats s;
  s.target = target;
  s.seeds = static_cast<int>(x.size());
  std::sort(x.begin(), x.end());
  for (std::size_t i = 1; i < x.size(); ++i) s.values.push_back(x[i] - x[i - 1]);
  s.spacings = static_cast<int>(s.values.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.spacings == 0) {
    s.mean = s.sd = s.cv = s.uniformity = s.multiples = s.misses = s.quality_of_feed = s.precision =
        nan;
    s.note = "fewer than two seeds (" + std::to_string(s.seeds) + "): no spacing";
    return s;
  }
  s.valid = true;
  double sum = 0.0;
  int n1 = 0, n2 = 0;
  std::vector<double> band;
  for (double v : s.values) {
    sum += v;
    if (v <= 0.5 * target)
      ++n1;
    else if (v > 1.5 * target)
      ++n2;
    else
      band.push_back(v);
  }
  const double n = static_cast<double>(s.spacings);
  s.mean = sum / n;
  s.sd = sample_sd(s.values);
  s.cv = 100.0 * s.sd / s.mean;
  s.uniformity = 100.0 - s.cv;
  s.multiples = 100.0 * n1 / n;
  s.misses = 100.0 * n2 / n;
  s.quality_of_feed = 100.0 - s.multiples - s.misses;
  s.precision = 100.0 * sample_sd(band) / target;
  if (s.spacings < 2) s.note = "one spacing: no standard deviation, CV, uniformity";
  if (band.size() < 2)
    s.note += std::string(s.note.empty() ? "" : "; ") +
              "fewer than two spacings in (0.5, 1.5] x_ref: no precision index";
  return s;
}

}  // namespace vp::metrics
