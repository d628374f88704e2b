#include "virtual_planter/calib/virtual_test.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/dem/rayleigh_time_step.hpp"

namespace vp::calib {

using config::ConfigNode;
using config::Dimension;
using config::Range;

namespace {

int material_index(const ConfigNode& root, const std::string& key,
                   const dem::MaterialTable& table) {
  try {
    return table.index(root.get_string(key));
  } catch (const std::invalid_argument& e) {
    throw root.error(key, e.what());
  }
}

}  // namespace

VirtualTestSoil load_virtual_test_soil(const ConfigNode& root) {
  VirtualTestSoil s;
  const std::filesystem::path file = root.get_string("materials");
  s.materials_file =
      (file.is_absolute() ? file : std::filesystem::path(root.file()).parent_path() / file)
          .lexically_normal()
          .string();
  s.materials = dem::load_materials_file(s.materials_file);
  s.soil = material_index(root, "soil", s.materials);
  s.steel = material_index(root, "steel", s.materials);
  s.radius = root.get_quantity("radius", Dimension::kLength, Range::left_open(0.0, 0.1));
  s.radius_spread = root.get_number("radius_spread", Range::right_open(0.0, 1.0));
  s.time_step = root.get_quantity("time_step", Dimension::kTime, Range::left_open(0.0, 1e-2));
  s.threads = int(root.get_int("threads", 1, 256));
  s.seed = std::uint64_t(root.get_int("seed", 0, 2147483647));
  const dem::Material& m = s.materials.material(s.soil);
  const double r_min = s.radius * (1.0 - s.radius_spread), fraction = 0.3;
  const double t_r = dem::rayleigh_time_step(r_min, m.density, m.shear_modulus, m.poisson_ratio);
  if (s.time_step > fraction * t_r)
    throw root.error("time_step",
                     dem::rayleigh_limit_exceeded(s.time_step, fraction, t_r, m.name, r_min));
  return s;
}

double quantity_or(const ConfigNode& section, const std::string& key, Dimension dim,
                   const Range& range, double fallback) {
  return section.has(key) ? section.get_quantity(key, dim, range) : fallback;
}

double number_or(const ConfigNode& section, const std::string& key, const Range& range,
                 double fallback) {
  return section.has(key) ? section.get_number(key, range) : fallback;
}

dem::InsertionTarget amount_or(const ConfigNode& section, const dem::InsertionTarget& fallback) {
  const bool count = section.has("particles"), mass = section.has("mass");
  if (count && mass) throw section.error("mass", "give particles or mass, not both");
  if (count) return {section.get_int("particles", 1, 10000000), 0.0};
  if (mass) return {0, section.get_quantity("mass", Dimension::kMass, Range::left_open(0.0, 1e3))};
  return fallback;
}

void require_parameter(bool ok, const std::string& test, const std::string& name, double value,
                       const std::string& allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg << test << ": " << name << " " << value << " is outside the allowed range " << allowed;
  throw std::invalid_argument(msg.str());
}

double max_radius(const VirtualTestSoil& soil) {
  return soil.radius * (1.0 + soil.radius_spread);
}

void report(const ProgressCallback& progress, const std::string& phase, double sim_time,
            double planned_end) {
  if (progress) progress({phase, sim_time, std::min(1.0, sim_time / planned_end)});
}

dem::SimulationSettings test_settings(const VirtualTestSoil& soil, const dem::Vec3& lo,
                                      const dem::Vec3& hi) {
  dem::SimulationSettings s;
  s.domain_min = lo;
  s.domain_max = hi;
  s.time_step = soil.time_step;
  s.skin = 0.5 * soil.radius;
  s.threads = soil.threads;
  return s;
}

std::int64_t steps_in(double duration, double dt) {
  return std::max<std::int64_t>(1, std::llround(duration / dt));
}

void run_phase(dem::Simulation& sim, double duration, const std::string& phase, double planned_end,
               const ProgressCallback& progress) {
  const std::int64_t steps = steps_in(duration, sim.time_step());
  const std::int64_t chunk = std::max<std::int64_t>(1, steps / 20);
  for (std::int64_t done = 0; done < steps; done += chunk) {
    sim.step(std::min(chunk, steps - done));
    report(progress, phase, sim.time(), planned_end);
  }
}

dem::InsertionResult pour_soil(dem::Simulation& sim, const VirtualTestSoil& soil,
                               const dem::Box& region, const dem::InsertionTarget& target,
                               double round_time, int max_rounds, double planned_end,
                               const ProgressCallback& progress) {
  dem::SphereFactory factory(region, {soil.radius, soil.radius_spread}, soil.soil, soil.seed);
  dem::InsertionResult total;
  for (int round = 0; round < max_rounds; ++round) {
    const dem::InsertionResult r =
        factory.insert(sim, {target.count > 0 ? target.count - total.inserted : 0,
                             target.mass > 0 ? target.mass - total.mass : 0.0});
    total.inserted += r.inserted;
    total.mass += r.mass;
    total.complete = r.complete;
    run_phase(sim, round_time, "pouring", planned_end, progress);
    if (r.complete) return total;
  }
  std::ostringstream msg;
  msg << "pouring soil: " << max_rounds << " rounds put " << total.inserted << " spheres ("
      << total.mass << " kg) into the region, short of the target ("
      << (target.count > 0 ? std::to_string(target.count) + " spheres" : "")
      << (target.mass > 0 ? std::to_string(target.mass) + " kg" : "")
      << "); enlarge the region or reduce the amount";
  throw std::runtime_error(msg.str());
}

void write_curve_csv(const std::string& path, const Curve& curve) {
  for (std::size_t i = 0; i < curve.rows.size(); ++i)
    if (curve.rows[i].size() != curve.header.size())
      throw std::runtime_error(path + ": row " + std::to_string(i) + " has " +
                               std::to_string(curve.rows[i].size()) + " cells, the header " +
                               std::to_string(curve.header.size()));
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  for (std::size_t j = 0; j < curve.header.size(); ++j) out << (j ? "," : "") << curve.header[j];
  out << '\n';
  for (std::size_t i = 0; i < curve.rows.size(); ++i) {
    for (std::size_t j = 0; j < curve.rows[i].size(); ++j)
      out << (j ? "," : "") << format_double(curve.rows[i][j]);
    out << '\n';
  }
  if (!out.flush()) throw std::runtime_error(path + ": write failed");
}

}  // namespace vp::calib
