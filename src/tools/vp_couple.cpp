// vp_couple CASE.yaml [--output DIR] [--package-root DIR] [--plain] [--bed-seed N] [--resume]
// Runs a coupled DEM-MBD case in one process (coupled_run.hpp), the same problem the ROS nodes
// run over topics: the DEM time step at start (coupled_case.hpp), progress on the console, the
// lost particles of the bed making and of the run at the end (lost_particles.hpp),
// DIR/coupling.csv (every body's state and wrench per step), DIR/joints.csv (every joint's
// and loop joint's state per step), with a seed meter DIR/metrics.json and metrics.csv (the
// seed metrics as metrics_node makes them, metrics/metrics_recorder.hpp, the parts' x from the
// multibody instead of tf), DIR/seeds.csv (with dem.seeds: every
// seed's trajectory at dem.output.seed_state_rate, coupled_run.hpp), DIR/summary.json and
// DIR/inputs/. --plain runs the case without its cost control (dem.sleep and dem.stream: the whole
// bed, every particle awake), --bed-seed the bed of another random seed (dem.bed.seed), both for
// comparisons (scripts/compare_cost_control.py). With the case's checkpoint_interval it writes
// DIR/checkpoints/run_<n>.ckp (run_checkpoint.hpp: the whole state and the records' sizes);
// --resume continues from the newest one with the same inputs (the records cut to what the
// checkpoint saw), ending with the same files as an uninterrupted run. Exit 1 with the error
// for bad input (and for --resume without a checkpoint of the same inputs).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "virtual_planter/config/text_file.hpp"
#include "virtual_planter/coupling/coupled_run.hpp"
#include "virtual_planter/coupling/run_checkpoint.hpp"
#include "virtual_planter/dem/lost_particles.hpp"
#include "virtual_planter/metrics/metrics_recorder.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  const std::string usage =
      "usage: vp_couple CASE.yaml [--output DIR] [--package-root DIR] [--plain] [--bed-seed N] "
      "[--resume]\n";
  std::string case_path, output = "output/couple", root = VP_PACKAGE_ROOT, bed_seed;
  bool plain = false, resume = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--output" && k + 1 < argc) {
      output = argv[++k];
    } else if (a == "--package-root" && k + 1 < argc) {
      root = argv[++k];
    } else if (a == "--plain") {
      plain = true;
    } else if (a == "--resume") {
      resume = true;
    } else if (a == "--bed-seed" && k + 1 < argc) {
      bed_seed = argv[++k];
    } else if (case_path.empty() && a.rfind("--", 0) != 0) {
      case_path = a;
    } else {
      std::cerr << usage;
      return 2;
    }
  }
  if (case_path.empty()) {
    std::cerr << usage;
    return 2;
  }
  try {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    vp::coupling::CoupledCase c = vp::coupling::load_case_file(case_path, root);
    if (plain) c.dem.sleep.enabled = c.dem.stream.enabled = false;
    if (!bed_seed.empty()) {
      const std::size_t end = bed_seed.find_first_not_of("0123456789");
      if (end != std::string::npos || bed_seed.size() > 9)
        throw std::runtime_error("--bed-seed " + bed_seed + ": a whole number in [0, 999999999]");
      c.dem.bed.seed = std::stoull(bed_seed);
    }
    std::cout << vp::coupling::time_step_line(c) << "\n";
    const std::string urdf = vp::config::read_text_file(c.urdf_file);
    const std::string case_text = vp::config::read_text_file(case_path);
    // What the case file does not say.
    const std::string options =
        (plain ? "--plain\n" : "") + (bed_seed.empty() ? "" : "--bed-seed " + bed_seed + "\n");
    const vp::coupling::CheckpointStore store(output, {"run"},
                                              vp::coupling::run_key(case_text + options, urdf));
    std::optional<vp::dem::BinaryReader> checkpoint;
    std::int64_t resume_step = 0;
    if (resume) checkpoint.emplace(store.read_latest("run", &resume_step));
    vp::coupling::save_inputs(output, case_text, urdf, c);
    std::ofstream(fs::path(output) / "inputs" / "vp_couple_options.txt") << options;
    vp::coupling::MbdSide mbd(c, urdf, c.urdf_file, root);
    vp::coupling::DemSide dem(c, vp::mbd::collision_shapes(urdf, c.urdf_file, root),
                              [&](const std::string& line) { std::cout << "  " << line << "\n"; });
    // The seed metrics as metrics_node computes them, the parts' x from the multibody.
    std::optional<vp::metrics::MetricsRecorder> metrics;
    if (!c.dem.seeds_file.empty() && c.mbd.seed_meter)
      metrics.emplace(c.metrics, c.mbd.settings.drive->speed, c.mbd.seed_meter->spacing,
                      c.dem.bed.size.mean_radius, c.dem.bed.width, c.dem.cloud_stride);
    std::int64_t kept[3] = {-1, -1, -1};  // bytes of coupling.csv, joints.csv, seeds.csv to keep
    if (checkpoint) {
      mbd.restore(*checkpoint);
      dem.restore(*checkpoint);
      for (std::int64_t& k : kept) k = checkpoint->get<std::int64_t>();
      if (metrics) metrics->set_state(vp::coupling::read_metrics_state(*checkpoint));
      checkpoint->finish();
      std::cout << "resuming from " << store.path("run", resume_step)
                << " at t = " << mbd.multibody().time() << " s (step " << resume_step << " of "
                << mbd.step_count() << ")" << std::endl;
    }
    vp::coupling::CouplingRecord record((fs::path(output) / "coupling.csv").string(), kept[0]);
    vp::coupling::JointRecord joints((fs::path(output) / "joints.csv").string(), kept[1]);
    std::optional<vp::coupling::SeedRecord> seeds;
    if (!c.dem.seeds_file.empty())
      seeds.emplace((fs::path(output) / "seeds.csv").string(), kept[2]);
    auto x_of = [&](const std::string& link) {
      return mbd.multibody().link_state(mbd.multibody().link_index(link)).position.x();
    };
    const double t_start = elapsed(), sim_start = mbd.multibody().time();
    const std::int64_t steps_start = dem.particle_steps();
    vp::coupling::RunSummary at_start;  // the particle-step sums before this process (resume)
    at_start.particle_steps = steps_start;
    at_start.awake_particle_steps = dem.awake_particle_steps();
    double last = t_start;
    vp::coupling::run_in_process(mbd, dem, [&](const auto& s, const auto& w) {
      record.write(s, w);
      joints.write(s.step, mbd.multibody());
      if (seeds && vp::coupling::due_at(s.time, w.end_time, c.dem.seed_state_rate)) {
        const auto now = dem.seeds();
        seeds->write(w.end_time, now);
        if (metrics) {
          std::vector<vp::metrics::SeedSample> samples;
          for (const auto& seed : now) samples.push_back({seed.id, seed.shape, seed.position});
          metrics->add_seeds(w.end_time, vp::metrics::parts_x(c.metrics, x_of), samples);
        }
      }
      if (metrics && vp::coupling::due_at(s.time, w.end_time, c.dem.cloud_rate)) {
        const double share = x_of(c.metrics.furrower);
        if (metrics->wants_cloud(share))
          metrics->add_cloud(w.end_time, share, dem.soil_cloud(c.dem.cloud_stride));
      }
      if (c.dem.surface_rate > 0 && vp::coupling::due_at(s.time, w.end_time, c.dem.surface_rate))
        vp::coupling::write_surface(output, dem, c.dem.surface_cell);
      if (vp::coupling::checkpoint_due(c, s.step + 1)) {
        vp::dem::BinaryWriter out = store.writer();
        mbd.save(out);
        dem.save(out);
        out.put(record.bytes());
        out.put(joints.bytes());
        out.put(seeds ? seeds->bytes() : std::int64_t(-1));
        if (metrics) vp::coupling::write_metrics_state(out, metrics->state());
        store.write("run", s.step + 1, out);
      }
      const double now = elapsed();
      if (now - last >= 2.0 || mbd.done()) {
        last = now;
        std::cout << vp::coupling::progress_line(
                         vp::coupling::run_progress(w.end_time, c.duration, now - t_start,
                                                    dem.particle_steps() - steps_start, sim_start))
                  << std::endl;
      }
    });
    if (c.dem.surface_rate > 0)  // and the end state
      vp::coupling::write_surface(output, dem, c.dem.surface_cell);
    vp::coupling::write_summary((fs::path(output) / "summary.json").string(),
                                vp::coupling::run_summary(dem, elapsed() - t_start, at_start));
    if (metrics) {
      metrics->finish();
      const vp::metrics::MetricsReport r = metrics->report();
      vp::metrics::write_metrics_json((fs::path(output) / "metrics.json").string(), r);
      vp::metrics::write_metrics_csv((fs::path(output) / "metrics.csv").string(), r);
      std::cout << vp::metrics::headline(r) << "\n";
    }
    std::cout << "coupled run: " << mbd.step_count() << " steps, "
              << dem.simulation().particles().size() << " spheres, coupling loop "
              << elapsed() - t_start << " s, " << dem.simulation().neighbor_builds()
              << " neighbour builds, " << dem.simulation().wall_builds()
              << " wall-list builds; wrote " << output << "/coupling.csv, joints.csv"
              << (seeds ? ", seeds.csv" : "") << (metrics ? ", metrics.json, metrics.csv" : "")
              << ", summary.json and inputs/\n"
              << vp::dem::lost_particles_line("bed making", dem.bed_lost_particles()) << "\n"
              << vp::dem::lost_particles_line("coupled run", dem.simulation().lost_particles())
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "vp_couple: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
