// vp_virtual_test: runs one virtual calibration test of the soil-steel contact parameters.
//   vp_virtual_test slip|repose|probe CONFIG.yaml [--output DIR] [--set PAIR.FIELD=VALUE ...]
// CONFIG.yaml: virtual_test.hpp (top-level keys) and the test's section (slip_test.hpp,
// repose_test.hpp, probe_test.hpp); config/calib/*_test.yaml are the reference files. --set
// overrides a contact parameter after loading (pair_overrides.hpp), e.g.
// --set soil_steel.static_friction=0.6; it may be repeated. Progress (sim time, percent, ETA)
// and, after each run, the lost particles (lost_particles.hpp: a WARNING when not zero in the
// probe test; the slip and repose tests drop the spheres that leave their plate by design) go
// to stderr. Writes, in DIR (default ./virtual_test_<test>):
//   curve.csv   slip: time, angle_deg, particles_on_plate; repose: rho, z_top, in_fit (the heap
//               outline); probe: time, displacement, depth, force, direction
//   result.json the test's results, lost_particles (spheres that left the domain), the
//               soil-steel and soil-soil parameters used, the overrides, the wall time
//   inputs/     copies of CONFIG.yaml and of its material file, and overrides.txt (the --set
//               values, one a line)
// Design mode: with --design DESIGN.csv (vp_doe design) and one --factor COLUMN=PAIR.FIELD:LOW:HIGH
// per design column to vary (design_runner.hpp), every row of the design runs the test at its
// actual levels (after the --set values), writes DIR/rows/<run>/{curve.csv,result.json} and
// appends its response (slip: slip_angle_deg, or end_angle_deg when not all slid off before
// max_angle; repose: repose_angle_deg; probe: peak_adhesion_n) to DIR/results.csv, which
// `vp_doe analyze --data DIR/results.csv --response <name>` reads. Rows already in results.csv
// are skipped, so an interrupted design resumes where it stopped. With --vary-seed each row
// pours its soil with seed + run number, so that rows (replicated centre points above all) differ
// in packing as repeated physical tests do; without it the DEM is deterministic and replicates
// are identical (no pure error). --analyze linear|interaction|quadratic: once every row has its
// response, fits that model to results.csv (response_surface.hpp, as vp_doe analyze) and writes
// its ANOVA to DIR/analysis.json.
// Backends (vp_batch, docs/cluster.md): --jobs N runs N rows at once on this machine,
// --backend slurm submits the rows without a response as a Slurm job array and the joining of
// results.csv (and the analysis) as a job after them (--dependency=afterok); --slurm-args
// passes partition, time, memory; --wait waits for the jobs. Each row is then a task
// `vp_virtual_test ... --row RUN` writing DIR/rows/RUN/{curve.csv,result.json,row.csv} (row.csv:
// the header and the row's line of results.csv), and the final step `... --collect` joins them
// into results.csv in the design's order: the same file as a run in one process. Logs in
// DIR/batch/.
// Exit status: 0 on success, 2 for command-line errors (unknown test or option, missing or
// malformed value), 1 for errors in the files or the run; messages start with
// "vp_virtual_test: ".
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/calib/design_runner.hpp"
#include "virtual_planter/calib/pair_overrides.hpp"
#include "virtual_planter/calib/probe_test.hpp"
#include "virtual_planter/calib/repose_test.hpp"
#include "virtual_planter/calib/response_surface.hpp"
#include "virtual_planter/calib/slip_test.hpp"
#include "virtual_planter/dem/lost_particles.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vp::calib;
using Clock = std::chrono::steady_clock;

const char* const kUsage =
    "usage: vp_virtual_test slip|repose|probe CONFIG.yaml [--output DIR] "
    "[--set PAIR.FIELD=VALUE ...]\n"
    "         [--design DESIGN.csv --factor COLUMN=PAIR.FIELD:LOW:HIGH ... [--vary-seed]\n"
    "          [--analyze linear|interaction|quadratic] [--backend local|slurm] [--jobs N]\n"
    "          [--slurm-args \"ARGS\"] [--wait]]\n"
    "  PAIR: soil_steel | soil_soil\n"
    "  FIELD: restitution | static_friction | rolling_friction | surface_energy |\n"
    "         plasticity_ratio | adhesion_exponent | tangential_stiffness_multiplier\n";

// A command-line error: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::string test, config, output, design;
  std::vector<std::string> set_texts;
  std::vector<PairOverride> overrides;
  std::vector<DesignFactor> factors;
  std::vector<std::string> factor_texts;
  bool vary_seed = false;
  std::string analyze;  // "" or the model to fit once the design is complete
  std::string backend = "local", slurm_args;
  long jobs = 1;
  bool wait = false;
  long row = -1;         // run only this design row (a batch task)
  bool collect = false;  // join the rows' results into results.csv (the batch's final step)
};

// The arguments without the ones roslaunch adds to every <node> (__name:=..., __log:=...), so
// that launch/virtual_test.launch can start the program.
std::vector<char*> without_ros_arguments(int argc, char** argv) {
  std::vector<char*> out;
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]).rfind("__", 0) != 0 ||
        std::string(argv[i]).find(":=") == std::string::npos)
      out.push_back(argv[i]);
  return out;
}

Arguments parse_arguments(int argc, char** argv) {
  if (argc < 3) throw UsageError("needs a test and a configuration file");
  Arguments a;
  a.test = argv[1];
  if (a.test != "slip" && a.test != "repose" && a.test != "probe")
    throw UsageError("unknown test '" + a.test + "'; allowed: slip, repose, probe");
  a.config = argv[2];
  a.output = "virtual_test_" + a.test;
  bool output_given = false;
  for (int i = 3; i < argc; i += 2) {
    const std::string name = argv[i];
    if (name == "--vary-seed" || name == "--wait" || name == "--collect") {
      (name == "--vary-seed" ? a.vary_seed : name == "--wait" ? a.wait : a.collect) = true;
      --i;
      continue;
    }
    static const std::vector<std::string> kValued = {"--output", "--set",        "--design",
                                                     "--factor", "--analyze",    "--backend",
                                                     "--jobs",   "--slurm-args", "--row"};
    if (std::find(kValued.begin(), kValued.end(), name) == kValued.end())
      throw UsageError("unknown option '" + name +
                       "'; allowed: --output, --set, --design, --factor, --vary-seed, --analyze, "
                       "--backend, --jobs, --slurm-args, --wait");
    if (i + 1 >= argc) throw UsageError("option " + name + " needs a value");
    const std::string value = argv[i + 1];
    if (name == "--output") {
      if (output_given) throw UsageError("option --output given twice");
      output_given = true;
      a.output = value;
      continue;
    }
    if (name == "--design") {
      a.design = value;
      continue;
    }
    if (name == "--analyze") {
      try {
        parse_model_kind(value);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option --analyze: ") + e.what());
      }
      a.analyze = value;
      continue;
    }
    if (name == "--backend") {
      if (value != "local" && value != "slurm")
        throw UsageError("option --backend: '" + value + "'; allowed: local, slurm");
      a.backend = value;
      continue;
    }
    if (name == "--slurm-args") {
      a.slurm_args = value;
      continue;
    }
    if (name == "--jobs" || name == "--row") {
      char* end = nullptr;
      const long v = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || v < (name == "--jobs" ? 1 : 0) || v > 1000000)
        throw UsageError("option " + name + ": '" + value + "'; allowed: " +
                         (name == "--jobs" ? "a whole number of rows at once, at least 1"
                                           : "a run number of the design"));
      (name == "--jobs" ? a.jobs : a.row) = v;
      continue;
    }
    if (name == "--factor") {
      try {
        a.factors.push_back(parse_design_factor(value));
        a.factor_texts.push_back(value);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option --factor: ") + e.what());
      }
      continue;
    }
    try {
      a.overrides.push_back(parse_pair_override(value));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("option --set: ") + e.what());
    }
    a.set_texts.push_back(value);
  }
  if (a.vary_seed && a.design.empty()) throw UsageError("--vary-seed needs --design");
  if (a.design.empty() != a.factors.empty())
    throw UsageError("--design and --factor go together (a design and the factors it varies)");
  const bool batch = a.backend != "local" || a.jobs != 1 || a.wait || !a.slurm_args.empty() ||
                     a.row >= 0 || a.collect || !a.analyze.empty();
  if (batch && a.design.empty())
    throw UsageError("--analyze, --backend, --jobs, --slurm-args and --wait need --design");
  return a;
}

// Prints at most one progress line a second.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::string test) : test_(std::move(test)) {}
  void operator()(const TestProgress& p) {
    const Clock::time_point now = Clock::now();
    if (now - last_ < std::chrono::seconds(1) && p.fraction < 1.0) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    std::ostringstream line;
    line.precision(3);
    line << "vp_virtual_test: " << test_ << ", " << p.phase << ": sim time " << std::fixed
         << p.sim_time << " s, " << std::setprecision(0) << 100.0 * p.fraction << " %, ETA ";
    if (p.fraction > 0)
      line << wall * (1.0 - p.fraction) / p.fraction << " s";
    else
      line << "unknown";
    std::cerr << line.str() << std::endl;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  std::string test_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_ - std::chrono::seconds(10);
};

// Members of a flat JSON object, in order.
class JsonObject {
 public:
  void number(const std::string& key, double v) {
    add(key, std::isfinite(v) ? format_double(v) : "null");
  }
  void boolean(const std::string& key, bool v) { add(key, v ? "true" : "false"); }
  void text(const std::string& key, const std::string& v) { add(key, quote(v)); }
  void object(const std::string& key, const JsonObject& v) { add(key, v.str("  ")); }
  std::string str(const std::string& indent = "") const {
    if (members_.empty()) return "{}";
    std::string s = "{";
    for (std::size_t k = 0; k < members_.size(); ++k)
      s += (k ? ",\n  " : "\n  ") + indent + members_[k];
    return s + "\n" + indent + "}";
  }

 private:
  static std::string quote(const std::string& v) {
    std::string s = "\"";
    for (const char c : v) {
      if (c == '"' || c == '\\') s += '\\';
      s += c;
    }
    return s + "\"";
  }
  void add(const std::string& key, const std::string& value) {
    members_.push_back(quote(key) + ": " + value);
  }
  std::vector<std::string> members_;
};

JsonObject pair_parameters(const VirtualTestSoil& soil, const std::string& pair) {
  JsonObject o;
  for (const std::string& f : pair_override_fields())
    o.number(f, pair_override_value(soil, pair, f));
  return o;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!(out << text) || !out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

void copy_inputs(const Arguments& a, const VirtualTestSoil& soil, const fs::path& dir) {
  fs::create_directories(dir);
  fs::copy_file(a.config, dir / fs::path(a.config).filename(),
                fs::copy_options::overwrite_existing);
  fs::copy_file(soil.materials_file, dir / fs::path(soil.materials_file).filename(),
                fs::copy_options::overwrite_existing);
  std::string sets;
  for (const std::string& s : a.set_texts) sets += s + "\n";
  write_text(dir / "overrides.txt", sets);
}

struct Outcome {
  Curve curve;
  double response = 0.0;  // the design response (see the header)
  std::int64_t lost_particles = 0;
  std::string lost_expected;  // why the test removes spheres, "" where it should not
};

// Runs the test; fills result with its values and returns its curve and response.
Outcome run(const Arguments& a, const vp::config::ConfigNode& root, const VirtualTestSoil& soil,
            ProgressPrinter& printer, JsonObject& result) {
  const vp::config::ConfigNode section = root.child(a.test);
  const ProgressCallback progress = [&](const TestProgress& p) { printer(p); };
  if (a.test == "slip") {
    const SlipTestParams params = load_slip_test_params(section);
    root.check_all_used();
    SlipTestResult r = run_slip_test(soil, params, progress);
    result.boolean("reached", r.reached);
    result.number("slip_angle_deg", r.slip_angle_deg);
    result.number("end_angle_deg", r.end_angle_deg);
    result.number("poured", double(r.poured));
    result.number("settled_on_plate", double(r.settled_on_plate));
    result.number("tilt_start_time_s", r.tilt_start_time);
    return {std::move(r.curve), r.reached ? r.slip_angle_deg : r.end_angle_deg, r.lost_particles,
            "spheres that slide off the plate fall out of the domain"};
  }
  if (a.test == "repose") {
    const ReposeTestParams params = load_repose_test_params(section);
    root.check_all_used();
    ReposeTestResult r = run_repose_test(soil, params, progress);
    result.number("repose_angle_deg", r.heap.angle_deg);
    result.boolean("fitted", r.heap.fitted);
    result.number("bins_used", r.heap.bins_used);
    result.number("heap_height_m", r.heap.height);
    result.number("heap_extent_m", r.heap.extent);
    result.number("slope", r.heap.slope);
    result.number("intercept_m", r.heap.intercept);
    result.number("poured", double(r.poured));
    result.number("poured_mass_kg", r.poured_mass);
    result.number("on_plate", double(r.on_plate));
    result.number("mass_on_plate_kg", r.mass_on_plate);
    result.number("column_height_m", r.column_height);
    result.number("lift_end_time_s", r.lift_end_time);
    return {std::move(r.heap.outline), r.heap.angle_deg, r.lost_particles,
            "spheres that roll off the plate fall out of the domain"};
  }
  const ProbeTestParams params = load_probe_test_params(section);
  root.check_all_used();
  ProbeTestResult r = run_probe_test(soil, params, progress);
  result.number("peak_adhesion_n", r.peak_adhesion);
  result.number("adhesion_pressure_pa", r.adhesion_pressure);
  result.number("adhesion_displacement_m", r.adhesion_displacement);
  result.number("max_push_n", r.max_push);
  result.number("push_displacement_m", r.push_displacement);
  result.number("particles", double(r.particles));
  result.number("sample_height_m", r.sample_height);
  result.number("start_height_m", r.start_height);
  result.number("travel_m", r.travel);
  return {std::move(r.curve), r.peak_adhesion, r.lost_particles, ""};
}

const char* response_name(const std::string& test) {
  return test == "slip"     ? "slip_angle_deg"
         : test == "repose" ? "repose_angle_deg"
                            : "peak_adhesion_n";
}

// One test run into dir: curve.csv and result.json; returns the response.
double run_into(const Arguments& a, const vp::config::ConfigNode& root, const VirtualTestSoil& soil,
                const std::vector<PairOverride>& overrides, const fs::path& dir) {
  ProgressPrinter printer(a.test);
  JsonObject result;
  result.text("test", a.test);
  result.text("config", a.config);
  result.text("materials", soil.materials_file);
  const Outcome outcome = run(a, root, soil, printer, result);
  result.number("lost_particles", double(outcome.lost_particles));
  result.object("soil_steel", pair_parameters(soil, "soil_steel"));
  result.object("soil_soil", pair_parameters(soil, "soil_soil"));
  JsonObject set;
  for (const PairOverride& o : overrides) set.number(o.pair + "." + o.field, o.value);
  result.object("overrides", set);
  result.number("wall_time_s", printer.elapsed());
  fs::create_directories(dir);
  write_curve_csv((dir / "curve.csv").string(), outcome.curve);
  write_text(dir / "result.json", result.str() + "\n");
  std::cout << result.str() << std::endl;
  std::cerr << "vp_virtual_test: "
            << vp::dem::lost_particles_line(a.test + " test", outcome.lost_particles,
                                            outcome.lost_expected)
            << std::endl;
  return outcome.response;
}

// --analyze: the ANOVA of the model fitted to DIR/results.csv, in DIR/analysis.json.
void write_analysis(const Arguments& a, const fs::path& dir) {
  if (a.analyze.empty()) return;
  std::vector<std::string> columns;
  for (const DesignFactor& f : a.factors) columns.push_back(f.column);
  const ResponseSurface fit = fit_response_surface_csv(
      (dir / "results.csv").string(), columns, response_name(a.test), parse_model_kind(a.analyze));
  write_text(dir / "analysis.json", anova_json(fit.anova) + "\n");
  std::cerr << "vp_virtual_test: " << a.analyze << " fit of " << response_name(a.test) << ": "
            << (dir / "analysis.json").string() << std::endl;
}

// This program's command line for a batch task, absolute paths, without the backend options.
std::vector<std::string> task_command(const Arguments& a) {
  std::vector<std::string> c = {fs::read_symlink("/proc/self/exe").string(),
                                a.test,
                                fs::absolute(a.config).string(),
                                "--output",
                                fs::absolute(a.output).string(),
                                "--design",
                                fs::absolute(a.design).string()};
  for (const std::string& t : a.set_texts) c.insert(c.end(), {"--set", t});
  for (const std::string& t : a.factor_texts) c.insert(c.end(), {"--factor", t});
  if (a.vary_seed) c.push_back("--vary-seed");
  return c;
}

// Replaces this process with cmd (cmd[0] looked up on PATH when it has no '/'); throws
// std::runtime_error with `problem` when that fails.
[[noreturn]] void exec(std::vector<std::string> cmd, const std::string& problem) {
  std::vector<char*> argv;
  for (std::string& s : cmd) argv.push_back(s.data());
  argv.push_back(nullptr);
  execvp(argv[0], argv.data());
  throw std::runtime_error(problem + " (" + std::strerror(errno) + ")");
}

std::string json_list(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t k = 0; k < items.size(); ++k) s += (k ? ", " : "") + json_string(items[k]);
  return s + "]";
}

// --backend slurm or --jobs N: the rows without a response as tasks of vp_batch (on PATH, from
// the workspace's setup.bash), the joining of results.csv (and the analysis) as its final step.
// Replaces this process with vp_batch, whose exit status is the run's.
int run_as_batch(const Arguments& a, const fs::path& dir, const std::vector<long>& pending,
                 int threads) {
  const std::vector<std::string> base = task_command(a);
  std::vector<std::string> then = base;
  then.push_back("--collect");
  if (!a.analyze.empty()) then.insert(then.end(), {"--analyze", a.analyze});
  const fs::path folder = fs::absolute(dir / "batch");
  fs::create_directories(folder);
  std::string tasks;
  for (long run : pending) {
    std::vector<std::string> c = base;
    c.insert(c.end(), {"--row", std::to_string(run)});
    tasks += std::string(tasks.empty() ? "" : ",\n  ") + "{\"name\": \"row_" + std::to_string(run) +
             "\", \"command\": " + json_list(c) + "}";
  }
  if (pending.empty()) {
    std::cerr << "vp_virtual_test: every design row has its response" << std::endl;
    exec(then, then[0] + ": cannot run");
  }
  const fs::path plan = folder / "plan.json";
  write_text(plan, "{\"name\": " + json_string("vp_virtual_test_" + a.test) + ", \"folder\": " +
                       json_string(folder.string()) + ",\n \"tasks\": [" + tasks +
                       "],\n \"then\": {\"name\": \"results\", \"command\": " + json_list(then) +
                       "},\n \"cpus_per_task\": " + std::to_string(threads) + "}\n");
  std::vector<std::string> cmd = {"vp_batch", plan.string(),          "--backend",    a.backend,
                                  "--jobs",   std::to_string(a.jobs), "--slurm-args", a.slurm_args};
  if (a.wait) cmd.push_back("--wait");
  exec(cmd, "vp_batch not found on PATH (source the workspace's devel/setup.bash)");
}

}  // namespace

int main(int raw_argc, char** raw_argv) {
  std::vector<char*> args = without_ros_arguments(raw_argc, raw_argv);
  const int argc = int(args.size());
  char** argv = args.data();
  Arguments a;
  try {
    if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
      std::cout << kUsage;
      return 0;
    }
    a = parse_arguments(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "vp_virtual_test: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    const vp::config::ConfigNode root = vp::config::ConfigNode::load_file(a.config);
    VirtualTestSoil soil = load_virtual_test_soil(root);
    apply_pair_overrides(soil, a.overrides);
    const fs::path dir = a.output;
    if (a.design.empty()) {
      copy_inputs(a, soil, dir / "inputs");
      run_into(a, root, soil, a.overrides, dir);
      return 0;
    }
    const std::string results = (dir / "results.csv").string();
    const auto row_results = [&](long run) {
      return (dir / "rows" / std::to_string(run) / "row.csv").string();
    };
    if (a.collect) {
      collect_design_results(a.design, a.factors, response_name(a.test), results, row_results);
      std::cerr << "vp_virtual_test: design done: " << results << std::endl;
      write_analysis(a, dir);
      return 0;
    }
    if (a.row < 0) {
      copy_inputs(a, soil, dir / "inputs");
      fs::copy_file(a.design, dir / "inputs" / fs::path(a.design).filename(),
                    fs::copy_options::overwrite_existing);
      if (a.backend == "slurm" || a.jobs > 1)
        return run_as_batch(
            a, dir,
            pending_design_runs(a.design, a.factors, response_name(a.test), results, row_results),
            soil.threads);
    } else {
      fs::create_directories(dir / "rows" / std::to_string(a.row));
    }
    int current = 0;
    const DesignRunSummary summary = run_design(
        a.design, a.factors, response_name(a.test), a.row < 0 ? results : row_results(a.row),
        [&](const std::vector<PairOverride>& levels) {
          VirtualTestSoil row = soil;
          apply_pair_overrides(row, levels);
          if (a.vary_seed) row.seed = soil.seed + std::uint64_t(current);
          std::vector<PairOverride> all = a.overrides;
          all.insert(all.end(), levels.begin(), levels.end());
          return run_into(a, root, row, all, dir / "rows" / std::to_string(current));
        },
        [&](int run, int runs, bool skipped) {
          current = run;
          std::cerr << "vp_virtual_test: design row " << run << " of " << runs
                    << (skipped ? ": already in results.csv, skipped" : "") << std::endl;
        },
        a.row);
    std::cerr << "vp_virtual_test: design done: " << summary.ran << " rows run, " << summary.skipped
              << " skipped; " << (a.row < 0 ? results : row_results(a.row)) << std::endl;
    if (a.row < 0) write_analysis(a, dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "vp_virtual_test: " << e.what() << std::endl;
    return 1;
  }
}
