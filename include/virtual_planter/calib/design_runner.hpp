// Running a design of experiments (doe_design.hpp): every row of a design CSV (vp_doe design)
// runs one virtual test at that row's actual factor levels and its response is appended to a
// results CSV that vp_doe analyze reads. Resumable: rows whose run number is already in the
// results file are skipped, and each row is written (and flushed) as soon as it is done, so an
// interrupted run loses at most the row in progress.
//
// Factors: design column (X1, X2, ...; dummy columns D1, ... are not run) -> a material-pair
// override PAIR.FIELD (pair_overrides.hpp) over an actual range [low, high]:
//   actual = (low + high) / 2 + coded (high - low) / 2          (doe_design.hpp, to_actual)
// Results file: "run,kind,<design columns>,<PAIR.FIELD columns (actual)>,<response>", numbers
// with 17 significant digits.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "virtual_planter/calib/doe_design.hpp"
#include "virtual_planter/calib/pair_overrides.hpp"

namespace vp::calib {

struct DesignFactor {
  std::string column;    // design CSV column, e.g. "X1"
  std::string override;  // PAIR.FIELD, e.g. "soil_steel.static_friction"
  FactorRange range;     // actual low / high
};

// Parses "X1=soil_steel.static_friction:0.2:0.8"; std::invalid_argument naming the text.
DesignFactor parse_design_factor(const std::string& text);

// One row's virtual test: the overrides at the row's actual levels -> the response.
using RowRunner = std::function<double(const std::vector<PairOverride>& levels)>;
// Progress: row number, rows in the design, whether it was skipped (already done).
using RowProgress = std::function<void(int run, int runs, bool skipped)>;

struct DesignRunSummary {
  int runs = 0;     // rows of the design
  int skipped = 0;  // already in the results file
  int ran = 0;
};

// Throws std::runtime_error naming the file for a design without the factor columns or a run
// column, a results file whose header differs from the one this run would write (another
// design or factor list) or whose last row was cut off (no end of line) or does not read
// (csv_table.hpp), and std::invalid_argument for a bad override.
// only_run >= 0 runs that design row alone (a task of a batch, vp_batch), std::runtime_error when
// the design has no such run.
DesignRunSummary run_design(const std::string& design_csv, const std::vector<DesignFactor>& factors,
                            const std::string& response, const std::string& results_csv,
                            const RowRunner& runner, const RowProgress& progress = {},
                            long only_run = -1);

// The design's run numbers, in the design's order.
std::vector<long> design_runs(const std::string& design_csv);

// The design's runs that have no results yet, neither in results_csv nor in their own file.
std::vector<long> pending_design_runs(const std::string& design_csv,
                                      const std::vector<DesignFactor>& factors,
                                      const std::string& response, const std::string& results_csv,
                                      const std::function<std::string(long run)>& results_of);

// Joins the rows of a design run as batch tasks, each in its own results file (run_design with
// only_run, results_of(run)), with the rows already in results_csv, into results_csv: its header,
// then every design row in the design's order, each line as its file holds it, so the file is
// the one a run of the whole design in one process writes. Written to a temporary file and
// renamed. Throws std::runtime_error naming the runs whose results are missing (nothing is
// written then) or a file whose header differs.
void collect_design_results(const std::string& design_csv, const std::vector<DesignFactor>& factors,
                            const std::string& response, const std::string& results_csv,
                            const std::function<std::string(long run)>& results_of);

}  // namespace vp::calib
