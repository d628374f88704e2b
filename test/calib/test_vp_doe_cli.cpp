// vp_doe as a user calls it: `analyze` prints the JSON of the issue for Montgomery's 2^2
// example (Design and Analysis of Experiments, the chemical process with three replicates), and
// bad input exits 1 with a message naming the file, line and column.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string output;  // stdout and stderr
};

CliResult run(const std::string& args) {
  CliResult r;
  FILE* p = popen((std::string(VP_DOE) + " " + args + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = p ? pclose(p) : -1;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / (std::to_string(getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(VpDoeCli, AnalyzePrintsTheAnovaJson) {
  const std::string csv = write("montgomery.csv",
                                "X1,X2,y\n-1,-1,28\n-1,-1,25\n-1,-1,27\n1,-1,36\n1,-1,32\n1,-1,"
                                "32\n-1,1,18\n-1,1,19\n-1,1,23\n1,1,31\n1,1,30\n1,1,29\n");
  const CliResult r = run("analyze --data " + csv + " --response y --model interaction");
  EXPECT_EQ(r.status, 0) << r.output;
  // SS_A = 625/3, SS_B = 75, SS_AB = 25/3, SS_E = 94/3 on 8 df; coefficient of A 25/6,
  // F_A = SS_A / (SS_E / 8). Compared as numbers: the last digit printed depends on the
  // compiler's rounding (gcc -march=native and clang -O1 differ).
  const auto number = [&](const std::string& within, const std::string& key) {
    const std::size_t from = r.output.find(within);
    const std::size_t at = from == std::string::npos ? from : r.output.find(key, from);
    EXPECT_NE(at, std::string::npos) << within << " ... " << key << " not in " << r.output;
    return at == std::string::npos ? NAN : std::strtod(r.output.c_str() + at + key.size(), nullptr);
  };
  EXPECT_EQ(r.output.rfind("{\"terms\":[{\"name\":\"X1\",", 0), 0u) << r.output;
  EXPECT_NEAR(number("\"name\":\"X1\"", "\"coef\":"), 25.0 / 6.0, 1e-12);
  EXPECT_NEAR(number("\"name\":\"X1\"", "\"ss\":"), 625.0 / 3.0, 1e-10);
  EXPECT_NEAR(number("\"name\":\"X1\"", "\"f\":"), (625.0 / 3.0) / (94.0 / 3.0 / 8.0), 1e-9);
  EXPECT_NEAR(number("\"name\":\"X2\"", "\"ss\":"), 75.0, 1e-10);
  EXPECT_NEAR(number("\"name\":\"X2\"", "\"df\":"), 1.0, 0.0);
  EXPECT_NEAR(number("\"name\":\"X1*X2\"", "\"ss\":"), 25.0 / 3.0, 1e-10);
  EXPECT_NEAR(number("\"residual\":", "\"ss\":"), 94.0 / 3.0, 1e-10);
  EXPECT_NEAR(number("\"residual\":", "\"df\":"), 8.0, 0.0);
  EXPECT_NE(r.output.find("\"lack_of_fit\":null"), std::string::npos) << r.output;
  EXPECT_NEAR(number("\"lack_of_fit\":null", "\"r2\":"), 0.902993, 1e-6);
  fs::remove(csv);
}

TEST(VpDoeCli, BadInputExitsOneNamingTheProblem) {
  const std::string csv = write("bad.csv", "X1,y\n-1,3\n1,a\n");
  CliResult r = run("analyze --data " + csv + " --response y --model linear");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(":3: column 'y': non-numeric value 'a'"), std::string::npos) << r.output;
  r = run("analyze --data " + csv + " --response z --model linear");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("required column 'z' not found"), std::string::npos) << r.output;
  r = run("analyze --data " + csv + " --response y --model cubic");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("linear"), std::string::npos) << r.output;
  // A factor column of the design deleted from the data: refused, not fitted without it.
  const std::string gap =
      write("gap.csv", "X1,X2,X4,y\n-1,-1,1,3\n1,-1,-1,4\n-1,1,-1,5\n1,1,1,7\n");
  r = run("analyze --data " + gap + " --response y --model linear");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("factor column 'X3' is missing (found X1, X2, X4"), std::string::npos)
      << r.output;
  r = run("analyze --data " + gap + " --response y --model linear --factors X1,X2,X4");
  EXPECT_EQ(r.status, 0) << r.output;
  fs::remove(gap);
  r = run("analyze --data " + csv + " --response y --model cubic");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("linear"), std::string::npos) << r.output;
  fs::remove(csv);
}

}  // namespace
