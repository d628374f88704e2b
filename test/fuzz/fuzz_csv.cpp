// libFuzzer target: read_numeric_csv (calib/csv_table.hpp) on the fuzz bytes as a file, first
// with no required column, then requiring every column of the header it read (the numeric path),
// and column_index / format_double on what it accepts. std::runtime_error is the documented
// refusal; a crash, a sanitizer finding or any other exception is a finding.
#include <cstdint>
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "virtual_planter/calib/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vp::calib;
  const std::string& path = vp::fuzz::write_input(data, size);
  try {
    const CsvTable any = read_numeric_csv(path, {});
    for (const std::string& name : any.header) column_index(any, name);
    const CsvTable numeric = read_numeric_csv(path, any.header);
    for (const auto& row : numeric.rows)
      for (const double v : row) format_double(v);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
