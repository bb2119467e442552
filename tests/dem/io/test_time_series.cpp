#include "tests/dem/io/io_test_support.h"

#include "core/errors.h"
#include "dem/io/time_series.h"

#include <doctest/doctest.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace chute::dem;
using namespace chute::testing;

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep))
    out.push_back(field);
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  return split(text, '\n');
}

} // namespace

TEST_SUITE("dem.io.time_series") {
  TEST_CASE("csv header names every column with its unit and rows round-trip to 10 digits") {
    const auto file = scratch_dir("csv") / "series.csv";
    TimeSeriesCsv csv(file,
                      {{"time", "s"}, {"kinetic_energy", "J"}, {"particles", "-"}, {"note", ""}});
    // The header is on disk before the first row.
    CHECK(read_file(file) == "time [s],kinetic_energy [J],particles [-],note\n");

    const std::vector<std::vector<double>> rows = {
        {0.0, 0.0, 0.0, 0.0},
        {1.0 / 3.0, std::numbers::pi * 1e-7, 12345.0, -2.5e300},
        {2.0 / 3.0, 6.02214076e23, 1.0e9, 1.0 - 1e-12}};
    for (std::size_t r = 0; r < rows.size(); ++r) {
      csv.row(rows[r]);
      // Flushed at once: a reader sees the row while the writer is still open.
      const auto text = lines(read_file(file));
      REQUIRE(text.size() == r + 2);
      const auto fields = split(text[r + 1], ',');
      REQUIRE(fields.size() == 4);
      for (std::size_t c = 0; c < 4; ++c) {
        CAPTURE(fields[c]);
        const double v = std::stod(fields[c]);
        const double want = rows[r][c];
        // %.10g keeps 10 significant digits: relative error at most 5e-10.
        CHECK(std::abs(v - want) <= 5e-10 * std::abs(want));
      }
    }
    CHECK(lines(read_file(file))[2].rfind("0.3333333333,", 0) == 0); // exactly %.10g
  }

  TEST_CASE("a row of the wrong length is a bug, not silently written") {
    const auto file = scratch_dir("csv_bad") / "series.csv";
    TimeSeriesCsv csv(file, {{"time", "s"}, {"mass", "kg"}});
    const std::vector<double> short_row = {1.0};
    CHECK_THROWS_AS(csv.row(short_row), chute::InternalError);
    CHECK(lines(read_file(file)).size() == 1);
  }

  TEST_CASE("a csv that cannot be created is an InputError on the output") {
    const auto file = scratch_dir("csv_missing") / "missing" / "series.csv";
    CHECK_THROWS_AS(TimeSeriesCsv(file, {{"time", "s"}}), chute::InputError);
  }

  TEST_CASE("a row that does not fit under a file-size limit is cut off: complete rows only") {
    // Issue 17 item 9. Under RLIMIT_FSIZE = 1000 B a write past the limit is cut short (the part
    // up to the limit lands in the file, then EFBIG). The header "a [s],b [-]\n" is 12 B; rows
    // "1234.567891,7\n" are 14 B: 70 rows fit (12 + 70 · 14 = 992 B), the 71st is cut at 1000 B
    // and must be removed again, leaving 992 B. A forked child sets the limit (SIGXFSZ ignored,
    // so the write fails instead of killing it) and reports how many rows were written.
    const auto file = scratch_dir("csv_limit") / "series.csv";
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{1000, 1000};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
        std::_Exit(100);
      int rows = 0;
      TimeSeriesCsv csv(file, {{"a", "s"}, {"b", "-"}});
      try {
        for (; rows < 200; ++rows)
          csv.row(std::vector<double>{1234.567891, 7.0});
        std::_Exit(102);
      } catch (const chute::InputError& e) {
        if (std::string(e.key()) != "output")
          std::_Exit(101);
      }
      // A later row fails too, and leaves the file as it was.
      try {
        csv.row(std::vector<double>{1.0, 2.0});
        std::_Exit(103);
      } catch (const chute::InputError&) {
      }
      std::_Exit(rows);
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 70);
    const std::string text = read_file(file);
    CHECK(text.size() == 992);
    REQUIRE(!text.empty());
    CHECK(text.back() == '\n');
    const auto all = lines(text);
    REQUIRE(all.size() == 71);
    for (std::size_t k = 1; k < all.size(); ++k)
      CHECK(all[k] == "1234.567891,7");
  }
}
