#include "virtual_planter/calib/design_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/config/text_file.hpp"

namespace vp::calib {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ",") + item;
  return s;
}

double number(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument("design factor '" + whole + "': '" + text +
                                "' is not a finite number");
  return v;
}

// The first line of an existing file ("" when it does not exist or is empty).
std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

DesignFactor parse_design_factor(const std::string& text) {
  const auto eq = text.find('=');
  const std::vector<std::string> parts =
      split(eq == std::string::npos ? "" : text.substr(eq + 1), ':');
  if (eq == 0 || eq == std::string::npos || parts.size() != 3)
    throw std::invalid_argument("design factor '" + text +
                                "': expected COLUMN=PAIR.FIELD:LOW:HIGH, e.g. "
                                "X1=soil_steel.static_friction:0.2:0.8");
  DesignFactor f{
      text.substr(0, eq), parts[0], {parts[0], number(parts[1], text), number(parts[2], text)}};
  if (!(f.range.low < f.range.high))
    throw std::invalid_argument("design factor '" + text + "': LOW must be below HIGH");
  parse_pair_override(f.override + "=" + parts[1]);  // checks the pair, the field and the range
  parse_pair_override(f.override + "=" + parts[2]);
  return f;
}

namespace {

std::vector<std::string> results_header(const std::vector<DesignFactor>& factors,
                                        const std::string& response) {
  std::vector<std::string> header = {"run", "kind"};
  for (const auto& f : factors) header.push_back(f.column);
  for (const auto& f : factors) header.push_back(f.override);
  header.push_back(response);
  return header;
}

// The whole data lines of a results file by run number (the first field of each line); a last
// line without its end of line was cut off while it was written and does not count.
std::map<long, std::string> result_lines(const std::string& path, const std::string& header) {
  std::map<long, std::string> lines;
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> all = split(text, '\n');
  all.pop_back();  // after the last end of line: empty, or a line cut off
  if (all.empty()) return lines;
  if (all.front() != header)
    throw std::runtime_error(path + ": its header '" + all.front() + "' differs from '" + header +
                             "' (another design or factor list)");
  for (std::size_t k = 1; k < all.size(); ++k)
    if (!all[k].empty()) lines[std::strtol(all[k].c_str(), nullptr, 10)] = all[k];
  return lines;
}

}  // namespace

std::vector<long> design_runs(const std::string& design_csv) {
  const CsvTable design = read_numeric_csv(design_csv, {"run"});
  std::vector<long> runs;
  for (const auto& row : design.rows) runs.push_back(std::lround(row[column_index(design, "run")]));
  return runs;
}

std::vector<long> pending_design_runs(const std::string& design_csv,
                                      const std::vector<DesignFactor>& factors,
                                      const std::string& response, const std::string& results_csv,
                                      const std::function<std::string(long run)>& results_of) {
  const std::string header = join(results_header(factors, response));
  const std::map<long, std::string> done = result_lines(results_csv, header);
  std::vector<long> pending;
  for (long run : design_runs(design_csv))
    if (!done.count(run) && !result_lines(results_of(run), header).count(run))
      pending.push_back(run);
  return pending;
}

void collect_design_results(const std::string& design_csv, const std::vector<DesignFactor>& factors,
                            const std::string& response, const std::string& results_csv,
                            const std::function<std::string(long run)>& results_of) {
  const std::string header = join(results_header(factors, response));
  const std::map<long, std::string> done = result_lines(results_csv, header);
  std::string text = header + "\n", missing;
  for (long run : design_runs(design_csv)) {
    auto it = done.find(run);
    if (it != done.end()) {
      text += it->second + "\n";
      continue;
    }
    const std::map<long, std::string> own = result_lines(results_of(run), header);
    if (own.count(run))
      text += own.at(run) + "\n";
    else
      missing += (missing.empty() ? "" : ", ") + std::to_string(run);
  }
  if (!missing.empty())
    throw std::runtime_error(results_csv + ": not written: the results of design runs " + missing +
                             " are missing (their tasks failed or have not run)");
  vp::config::write_file_atomically(results_csv, text);
}

DesignRunSummary run_design(const std::string& design_csv, const std::vector<DesignFactor>& factors,
                            const std::string& response, const std::string& results_csv,
                            const RowRunner& runner, const RowProgress& progress, long only_run) {
  std::vector<std::string> required = {"run"};
  for (const auto& f : factors) required.push_back(f.column);
  const CsvTable design = read_numeric_csv(design_csv, required);
  const std::vector<std::string> header = results_header(factors, response);
  const std::size_t run_column = column_index(design, "run");
  if (only_run >= 0 && std::none_of(design.rows.begin(), design.rows.end(), [&](const auto& row) {
        return std::lround(row[run_column]) == only_run;
      }))
    throw std::runtime_error(design_csv + ": the design has no run " + std::to_string(only_run));

  std::set<long> done;
  const std::string existing = first_line(results_csv);
  if (!existing.empty()) {
    if (existing != join(header))
      throw std::runtime_error(results_csv + ": its header '" + existing + "' differs from '" +
                               join(header) +
                               "' (another design or factor list); use another "
                               "results file");
    // Rows are written whole with their end of line: a last line without one was cut off while
    // it was written, and a number cut short would still parse (and the next row be glued on).
    std::ifstream in(results_csv, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!text.empty() && text.back() != '\n')
      throw std::runtime_error(
          results_csv + ":" + std::to_string(std::count(text.begin(), text.end(), '\n') + 1) +
          ": the last row has no end of line (cut off while it was written?); delete that line "
          "and run again to redo its row");
    const CsvTable previous = read_numeric_csv(results_csv, {"run", response});
    for (const auto& row : previous.rows)
      done.insert(std::lround(row[column_index(previous, "run")]));
  }
  std::ofstream out(results_csv, std::ios::app);
  if (!out) throw std::runtime_error(results_csv + ": cannot write the results");
  if (existing.empty()) out << join(header) << "\n" << std::flush;

  const auto kind = std::find(design.header.begin(), design.header.end(), "kind");
  DesignRunSummary summary;
  summary.runs = int(design.rows.size());
  for (std::size_t r = 0; r < design.rows.size(); ++r) {
    const std::vector<double>& row = design.rows[r];
    const long run = std::lround(row[run_column]);
    if (only_run >= 0 && run != only_run) continue;
    if (done.count(run)) {
      ++summary.skipped;
      if (progress) progress(int(run), summary.runs, true);
      continue;
    }
    if (progress) progress(int(run), summary.runs, false);
    std::vector<PairOverride> levels;
    std::vector<double> coded, actual;
    for (const auto& f : factors) {
      coded.push_back(row[column_index(design, f.column)]);
      actual.push_back(to_actual(coded.back(), f.range));
      levels.push_back(parse_pair_override(f.override + "=" + format_double(actual.back())));
    }
    const double y = runner(levels);
    out << run << ","
        << (kind == design.header.end() ? "" : design.cells[r][kind - design.header.begin()]);
    for (double c : coded) out << "," << format_double(c);
    for (double a : actual) out << "," << format_double(a);
    out << "," << format_double(y) << "\n" << std::flush;
    if (!out)
      throw std::runtime_error(results_csv + ": writing run " + std::to_string(run) + " failed");
    ++summary.ran;
  }
  return summary;
}

}  // namespace vp::calib
