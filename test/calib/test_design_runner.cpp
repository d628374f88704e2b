// Running a design row by row into a results file: actual levels, resuming after an
// interruption, a results file vp_doe can analyse (the fit recovers the known response), and
// damaged design and results files refused by line; the rows run as separate tasks (a batch)
// and joined into the same results file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "virtual_planter/calib/csv_table.hpp"
#include "virtual_planter/calib/design_runner.hpp"
#include "virtual_planter/calib/response_surface.hpp"

#include "temp_files.hpp"

namespace {

namespace fs = std::filesystem;
using vp::calib::DesignFactor;
using vp::calib::PairOverride;

// y = 10 + 3 mu - 2 gamma at the actual levels.
double response(const std::vector<PairOverride>& levels) {
  return 10.0 + 3.0 * levels.at(0).value - 2.0 * levels.at(1).value;
}

TEST(DesignRunner, RunsEveryRowOnceAcrossAnInterruption) {
  const fs::path dir = vp::test::temp_dir("design_runner");
  const std::string design = (dir / "ccd.csv").string();
  const std::string results = (dir / "results.csv").string();
  vp::calib::write_design_csv(
      design, vp::calib::central_composite(2, vp::calib::CcdType::kRotatable, 3), {});
  const std::vector<DesignFactor> factors = {
      vp::calib::parse_design_factor("X1=soil_steel.static_friction:0.2:0.8"),
      vp::calib::parse_design_factor("X2=soil_steel.surface_energy:0.5:2")};
  EXPECT_EQ(factors[1].override, "soil_steel.surface_energy");
  EXPECT_DOUBLE_EQ(factors[1].range.high, 2.0);

  int calls = 0;
  auto interrupted = [&](const std::vector<PairOverride>& levels) {
    if (++calls > 4) throw std::runtime_error("interrupted");
    return response(levels);
  };
  EXPECT_THROW(vp::calib::run_design(design, factors, "y", results, interrupted),
               std::runtime_error);
  const auto second = vp::calib::run_design(design, factors, "y", results, response);
  EXPECT_EQ(second.runs, 4 + 4 + 3);
  EXPECT_EQ(second.skipped, 4);
  EXPECT_EQ(second.ran, 7);

  const vp::calib::CsvTable t = vp::calib::read_numeric_csv(results, {"X1", "X2", "y"});
  ASSERT_EQ(t.rows.size(), 11u);
  EXPECT_EQ(t.header,
            (std::vector<std::string>{"run", "kind", "X1", "X2", "soil_steel.static_friction",
                                      "soil_steel.surface_energy", "y"}));
  Eigen::MatrixXd x(11, 2);
  Eigen::VectorXd y(11);
  for (int r = 0; r < 11; ++r) {
    x(r, 0) = t.rows[r][2];
    x(r, 1) = t.rows[r][3];
    y[r] = t.rows[r][6];
    // Actual = centre + coded * half range.
    EXPECT_NEAR(t.rows[r][4], 0.5 + 0.3 * x(r, 0), 1e-12);
    EXPECT_NEAR(t.rows[r][5], 1.25 + 0.75 * x(r, 1), 1e-12);
  }
  // In coded units y = 10 + 3 (0.5 + 0.3 x1) - 2 (1.25 + 0.75 x2) = 9 + 0.9 x1 - 1.5 x2.
  const auto fit =
      vp::calib::fit_response_surface(x, y, {"X1", "X2"}, vp::calib::ModelKind::kLinear);
  EXPECT_NEAR(fit.beta[0], 9.0, 1e-9);
  EXPECT_NEAR(fit.beta[1], 0.9, 1e-9);
  EXPECT_NEAR(fit.beta[2], -1.5, 1e-9);

  // A third call finds every row done.
  const auto third = vp::calib::run_design(design, factors, "y", results, response);
  EXPECT_EQ(third.ran, 0);
  EXPECT_EQ(third.skipped, 11);
  // Another factor list does not append to these results.
  EXPECT_THROW(vp::calib::run_design(design, {factors[0]}, "y", results, response),
               std::runtime_error);
}

TEST(DesignRunner, RejectsMalformedFactors) {
  EXPECT_THROW(vp::calib::parse_design_factor("X1=soil_steel.static_friction:0.8:0.2"),
               std::invalid_argument);
  EXPECT_THROW(vp::calib::parse_design_factor("X1=soil_steel.friction:0.2:0.8"),
               std::invalid_argument);
  EXPECT_THROW(vp::calib::parse_design_factor("soil_steel.static_friction:0.2:0.8"),
               std::invalid_argument);
  EXPECT_THROW(vp::calib::parse_design_factor("X1=soil_steel.restitution:0.2:1.5"),
               std::invalid_argument);
}

}  // namespace

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(DesignRunner, RowsRunAsTasksJoinIntoTheFileOfAWholeRun) {
  const fs::path dir = vp::test::temp_dir("design_runner");
  const std::string design = (dir / "ccd.csv").string();
  vp::calib::write_design_csv(
      design, vp::calib::central_composite(2, vp::calib::CcdType::kRotatable, 3), {});
  const std::vector<DesignFactor> factors = {
      vp::calib::parse_design_factor("X1=soil_steel.static_friction:0.2:0.8"),
      vp::calib::parse_design_factor("X2=soil_steel.surface_energy:0.5:2")};
  const std::string whole = (dir / "whole.csv").string();
  vp::calib::run_design(design, factors, "y", whole, response);

  // Run 2 is already in the joined file (a local run cut off after it); the others run alone.
  const std::string joined = (dir / "results.csv").string();
  vp::calib::run_design(design, factors, "y", joined, response, {}, 1);
  vp::calib::run_design(design, factors, "y", joined, response, {}, 2);
  const auto own = [&](long run) { return (dir / ("row_" + std::to_string(run))).string(); };
  const std::vector<long> runs = vp::calib::design_runs(design);
  ASSERT_EQ(runs.size(), 11u);
  std::vector<long> expected_pending(runs.begin() + 2, runs.end());
  EXPECT_EQ(vp::calib::pending_design_runs(design, factors, "y", joined, own), expected_pending);
  for (long run : expected_pending) {
    const auto s = vp::calib::run_design(design, factors, "y", own(run), response, {}, run);
    EXPECT_EQ(s.ran, 1);
  }
  EXPECT_TRUE(vp::calib::pending_design_runs(design, factors, "y", joined, own).empty());

  // A task's file cut off in its row does not count, and the join refuses to write without it.
  const std::string row5 = read_all(own(5));
  std::ofstream(own(5), std::ios::binary) << row5.substr(0, row5.size() - 3);
  EXPECT_EQ(vp::calib::pending_design_runs(design, factors, "y", joined, own),
            std::vector<long>{5});
  try {
    vp::calib::collect_design_results(design, factors, "y", joined, own);
    ADD_FAILURE() << "joined with a row missing";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("design runs 5 are missing"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(vp::calib::read_numeric_csv(joined, {"y"}).rows.size(), 2u);  // left as it was

  std::ofstream(own(5), std::ios::binary) << row5;
  vp::calib::collect_design_results(design, factors, "y", joined, own);
  EXPECT_EQ(read_all(joined), read_all(whole));
  EXPECT_THROW(vp::calib::run_design(design, factors, "y", joined, response, {}, 99),
               std::runtime_error);
}

}  // namespace

// A results file whose last row was cut off (the machine lost power while it was written) or
// that has a response that is not a number is refused with its line and column, and nothing is
// appended to it; a design file with a ragged row or an empty one is refused the same way
// before any row runs.
TEST(DesignRunner, DamagedDesignOrResultsFilesAreRefusedByLine) {
  const fs::path dir = vp::test::temp_dir("design_runner");
  const std::string design = (dir / "pb.csv").string();
  const std::string results = (dir / "results.csv").string();
  vp::calib::write_design_csv(
      design, vp::calib::central_composite(2, vp::calib::CcdType::kRotatable, 1), {});
  const std::vector<DesignFactor> factors = {
      vp::calib::parse_design_factor("X1=soil_steel.static_friction:0.2:0.8"),
      vp::calib::parse_design_factor("X2=soil_steel.surface_energy:0.5:2")};
  int calls = 0;
  auto counted = [&](const std::vector<PairOverride>& levels) {
    ++calls;
    return response(levels);
  };
  vp::calib::run_design(design, factors, "y", results, counted);
  std::stringstream whole;
  whole << std::ifstream(results).rdbuf();
  const std::string good = whole.str();
  const int lines = int(std::count(good.begin(), good.end(), '\n'));

  // Cut inside the last response: the number still parses, the missing end of line tells.
  const std::string cut = good.substr(0, good.size() - 3);
  std::ofstream(results, std::ios::trunc) << cut;
  calls = 0;
  std::string e = error_of([&] { vp::calib::run_design(design, factors, "y", results, counted); });
  EXPECT_EQ(e, results + ":" + std::to_string(lines) +
                   ": the last row has no end of line (cut off while it was written?); delete "
                   "that line and run again to redo its row");
  EXPECT_EQ(calls, 0);
  std::stringstream after;
  after << std::ifstream(results).rdbuf();
  EXPECT_EQ(after.str(), cut);  // nothing appended
  // Cut with its end of line gone and a cell short.
  std::string ragged = good.substr(0, good.rfind(','));
  ragged = ragged.substr(0, ragged.rfind(',')) + "\n";
  std::ofstream(results, std::ios::trunc) << ragged;
  e = error_of([&] { vp::calib::run_design(design, factors, "y", results, counted); });
  EXPECT_NE(e.find(results + ":" + std::to_string(lines) + ": row has 5 cells"), std::string::npos)
      << e;

  std::string text = good;
  text.replace(text.rfind(',') + 1, std::string::npos, "oops\n");
  std::ofstream(results, std::ios::trunc) << text;
  e = error_of([&] { vp::calib::run_design(design, factors, "y", results, counted); });
  EXPECT_NE(e.find(":" + std::to_string(lines) + ": column 'y': non-numeric value 'oops'"),
            std::string::npos)
      << e;

  fs::remove(results);
  std::ofstream(design, std::ios::trunc) << "run,kind,X1,X2\n1,factorial,1\n";
  e = error_of([&] { vp::calib::run_design(design, factors, "y", results, counted); });
  EXPECT_NE(e.find(design + ":2: row has 3 cells but the header has 4 columns"), std::string::npos)
      << e;
  std::ofstream(design, std::ios::trunc) << "";
  e = error_of([&] { vp::calib::run_design(design, factors, "y", results, counted); });
  EXPECT_EQ(e, design + ": empty file (expected a header line)");
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(fs::exists(results));
}
