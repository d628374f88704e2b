// vp_doe: design-of-experiments front end for calibrating simulation parameters.
//   vp_doe design pb --factors N [--center N] [--ranges name:low:high,...] --output FILE.csv
//   vp_doe design ccd --factors N --type rotatable|face-centered [--center N] [--ranges ...]
//          --output FILE.csv
//   vp_doe analyze --data FILE.csv --response NAME --model linear|interaction|quadratic
//          [--factors X1,X2,...]   (default: X1 ... Xk, all of them; a gap is an error)
//   vp_doe optimize --data FILE.csv --response NAME --model M --target VALUE [--bound B]
//          [--fix X3=0,...] [--ranges name:low:high,...] [--factors X1,X2,...]
// analyze prints the ANOVA of response_surface.hpp as JSON; optimize fits the same model and
// prints the coded (and, with --ranges, actual) factor levels whose prediction meets the target
// (surface_optimizer.hpp). Factor columns default to every column named X<number>; dummy columns
// D<number> and others are used only when listed in --factors. --center defaults to 0 for pb and
// 5 for ccd (Myers & Montgomery recommend 3 to 5 centre runs).
// Exit status: 0 on success, 2 for command-line errors (unknown subcommand or option, missing or
// malformed value), 1 for errors in the data or from the library; messages start with "vp_doe: ".
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/calib/doe_design.hpp"
#include "virtual_planter/calib/response_surface.hpp"
#include "virtual_planter/calib/surface_optimizer.hpp"

namespace {

using namespace vp::calib;

const char* const kUsage =
    "usage:\n"
    "  vp_doe design pb --factors N [--center N] [--ranges name:low:high,...] --output FILE.csv\n"
    "  vp_doe design ccd --factors N --type rotatable|face-centered [--center N]\n"
    "         [--ranges name:low:high,...] --output FILE.csv\n"
    "  vp_doe analyze --data FILE.csv --response NAME --model linear|interaction|quadratic\n"
    "         [--factors X1,X2,...]\n"
    "  vp_doe optimize --data FILE.csv --response NAME --model linear|interaction|quadratic\n"
    "         --target VALUE [--bound B] [--fix X3=0,...] [--ranges name:low:high,...]\n"
    "         [--factors X1,X2,...]\n";

// A command-line error: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Options = std::map<std::string, std::string>;

// Parses "--name value" pairs from argv[first..], accepting only ALLOWED names.
Options parse_options(int argc, char** argv, int first, const std::set<std::string>& allowed,
                      const std::string& command) {
  Options options;
  for (int i = first; i < argc; i += 2) {
    const std::string name = argv[i];
    if (allowed.count(name) == 0) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw UsageError("unknown option '" + name + "' for '" + command + "'; allowed: " + list);
    }
    if (i + 1 >= argc) throw UsageError("option " + name + " needs a value");
    if (options.count(name)) throw UsageError("option " + name + " given twice");
    options[name] = argv[i + 1];
  }
  return options;
}

const std::string& required(const Options& options, const std::string& name,
                            const std::string& command) {
  const auto it = options.find(name);
  if (it == options.end()) throw UsageError("'" + command + "' needs option " + name);
  return it->second;
}

std::string optional(const Options& options, const std::string& name, const std::string& dflt) {
  const auto it = options.find(name);
  return it == options.end() ? dflt : it->second;
}

int parse_int(const std::string& text, const std::string& option) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < -1000000 ||
      v > 1000000)
    throw UsageError("option " + option + ": '" + text + "' is not an integer");
  return static_cast<int>(v);
}

double parse_number(const std::string& text, const std::string& option) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    throw UsageError("option " + option + ": '" + text + "' is not a finite number");
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

std::vector<FactorRange> parse_ranges(const std::string& text) {
  std::vector<FactorRange> ranges;
  for (const std::string& item : split(text, ',')) {
    const std::vector<std::string> parts = split(item, ':');
    if (parts.size() != 3 || parts[0].empty())
      throw UsageError("option --ranges: '" + item + "' is not name:low:high");
    FactorRange r{parts[0], parse_number(parts[1], "--ranges"), parse_number(parts[2], "--ranges")};
    if (!(r.low < r.high)) throw UsageError("option --ranges: '" + item + "' needs low < high");
    ranges.push_back(r);
  }
  return ranges;
}

std::map<std::string, double> parse_fixed(const std::string& text) {
  std::map<std::string, double> fixed;
  for (const std::string& item : split(text, ',')) {
    const std::vector<std::string> parts = split(item, '=');
    if (parts.size() != 2 || parts[0].empty())
      throw UsageError("option --fix: '" + item + "' is not NAME=coded_value");
    if (fixed.count(parts[0])) throw UsageError("option --fix: factor " + parts[0] + " twice");
    fixed[parts[0]] = parse_number(parts[1], "--fix");
  }
  return fixed;
}

int design(int argc, char** argv) {
  if (argc < 3) throw UsageError("'design' needs a design type; allowed: pb, ccd");
  const std::string type = argv[2];
  if (type != "pb" && type != "ccd")
    throw UsageError("unknown design type '" + type + "'; allowed: pb, ccd");
  std::set<std::string> allowed = {"--factors", "--center", "--ranges", "--output"};
  if (type == "ccd") allowed.insert("--type");
  const std::string command = "design " + type;
  const Options o = parse_options(argc, argv, 3, allowed, command);
  const int factors = parse_int(required(o, "--factors", command), "--factors");
  const std::string output = required(o, "--output", command);
  const int center = parse_int(optional(o, "--center", type == "pb" ? "0" : "5"), "--center");
  std::vector<FactorRange> ranges;
  if (o.count("--ranges")) ranges = parse_ranges(o.at("--ranges"));
  if (!ranges.empty() && static_cast<int>(ranges.size()) != factors)
    throw UsageError("option --ranges: " + std::to_string(ranges.size()) + " ranges for " +
                     std::to_string(factors) + " factors");
  Design d;
  std::string summary;
  try {
    if (type == "pb") {
      d = plackett_burman(factors, center);
      summary = "Plackett-Burman, " + std::to_string(d.coded.cols()) + " columns";
    } else {
      CcdType t = parse_ccd_type(required(o, "--type", command));
      d = central_composite(factors, t, center);
      summary = "central composite, alpha " + format_double(ccd_alpha(factors, t));
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  write_design_csv(output, d, ranges);
  std::cout << "wrote " << d.coded.rows() << " runs (" << summary << ") to " << output << "\n";
  return 0;
}

// True for the default factor columns "X<number>".
bool is_default_factor(const std::string& name) {
  return name.size() > 1 && name[0] == 'X' &&
         name.find_first_not_of("0123456789", 1) == std::string::npos;
}

// Reads the data file and fits the model named by the options (shared by analyze and optimize).
ResponseSurface fit_from_options(const Options& o, const std::string& command) {
  const std::string data = required(o, "--data", command);
  const std::string response = required(o, "--response", command);
  ModelKind kind = ModelKind::kLinear;
  try {
    kind = parse_model_kind(required(o, "--model", command));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --model: ") + e.what());
  }
  std::vector<std::string> factors;
  if (o.count("--factors")) {
    factors = split(o.at("--factors"), ',');
    for (const std::string& f : factors)
      if (f.empty())
        throw UsageError("option --factors: empty factor name in '" + o.at("--factors") + "'");
  } else {
    const CsvTable header_only = read_numeric_csv(data, {});
    for (const std::string& h : header_only.header)
      if (is_default_factor(h) && h != response) factors.push_back(h);
    if (factors.empty())
      throw std::runtime_error(data + ": no factor columns named X<number>; give --factors");
    // The default factors are X1 ... Xk as vp_doe design writes them: a missing one (a column
    // deleted or renamed) would silently fit the others.
    std::set<long> numbers;
    std::string found;
    for (const std::string& f : factors) {
      numbers.insert(std::strtol(f.c_str() + 1, nullptr, 10));
      found += (found.empty() ? "" : ", ") + f;
    }
    for (long k = 1; k <= *numbers.rbegin(); ++k)
      if (!numbers.count(k))
        throw std::runtime_error(
            data + ": factor column 'X" + std::to_string(k) + "' is missing (found " + found +
            "; the default factors are X1 to X" + std::to_string(*numbers.rbegin()) +
            "); give --factors to fit a subset");
  }
  for (const std::string& f : factors)
    if (f == response)
      throw UsageError("response column '" + response + "' is also listed in --factors");
  return fit_response_surface_csv(data, factors, response, kind);
}

int analyze(int argc, char** argv) {
  const Options o =
      parse_options(argc, argv, 2, {"--data", "--response", "--model", "--factors"}, "analyze");
  std::cout << anova_json(fit_from_options(o, "analyze").anova) << "\n";
  return 0;
}

int optimize(int argc, char** argv) {
  const Options o = parse_options(
      argc, argv, 2,
      {"--data", "--response", "--model", "--factors", "--target", "--bound", "--fix", "--ranges"},
      "optimize");
  const double target = parse_number(required(o, "--target", "optimize"), "--target");
  TargetSearchOptions options;
  options.bound = parse_number(optional(o, "--bound", "1"), "--bound");
  if (!(options.bound > 0.0)) throw UsageError("option --bound: must be > 0");
  if (o.count("--fix")) options.fixed = parse_fixed(o.at("--fix"));
  std::vector<FactorRange> ranges;
  if (o.count("--ranges")) ranges = parse_ranges(o.at("--ranges"));
  const ResponseSurface surface = fit_from_options(o, "optimize");
  if (!ranges.empty() && ranges.size() != surface.factors.size())
    throw UsageError("option --ranges: " + std::to_string(ranges.size()) + " ranges for " +
                     std::to_string(surface.factors.size()) + " factors");
  const TargetSearchResult r = solve_for_target(surface, target, options, ranges);
  std::string out = "{\"coded\":{";
  for (std::size_t i = 0; i < surface.factors.size(); ++i)
    out += (i ? "," : "") + json_string(surface.factors[i]) + ":" + json_number(r.coded(i));
  out += "},\"actual\":";
  if (ranges.empty()) {
    out += "null";
  } else {
    out += "{";
    for (std::size_t i = 0; i < ranges.size(); ++i)
      out += (i ? "," : "") + json_string(ranges[i].name) + ":" + json_number(r.actual[i]);
    out += "}";
  }
  out += ",\"predicted\":" + json_number(r.predicted) + ",\"target\":" + json_number(target) +
         ",\"bound\":" + json_number(options.bound) +
         ",\"reached\":" + (r.reached ? "true" : "false") + "}";
  std::cout << out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw UsageError("missing subcommand; allowed: design, analyze, optimize");
    const std::string sub = argv[1];
    if (sub == "-h" || sub == "--help" || sub == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (sub == "design") return design(argc, argv);
    if (sub == "analyze") return analyze(argc, argv);
    if (sub == "optimize") return optimize(argc, argv);
    throw UsageError("unknown subcommand '" + sub + "'; allowed: design, analyze, optimize");
  } catch (const UsageError& e) {
    std::cerr << "vp_doe: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vp_doe: " << e.what() << "\n";
    return 1;
  }
}
