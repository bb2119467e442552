#include "dem/io/time_series.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>

namespace chute::dem {

namespace {

bool csv_safe(const std::string& s) {
  return s.find_first_of(",\"\r\n") == std::string::npos;
}

[[noreturn]] void cannot_write(const std::filesystem::path& file, int error) {
  throw InputError("output",
                   fmt::format("cannot write '{}': {}", file.string(), std::strerror(error)));
}

} // namespace

TimeSeriesCsv::TimeSeriesCsv(const std::filesystem::path& file, std::vector<Column> columns)
    : TimeSeriesCsv(file, std::move(columns), -std::numeric_limits<double>::infinity()) {}

TimeSeriesCsv::TimeSeriesCsv(std::filesystem::path file, std::vector<Column> columns,
                             double keep_until)
    : file_(std::move(file)), columns_(std::move(columns)) {
  CHUTE_REQUIRE(!columns_.empty(), "a time series has at least one column");
  std::string header;
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const Column& c = columns_[k];
    CHUTE_REQUIRE(!c.name.empty() && csv_safe(c.name) && csv_safe(c.unit),
                  "column names and units are plain CSV fields");
    if (k > 0)
      header += ',';
    header += c.unit.empty() ? c.name : fmt::format("{} [{}]", c.name, c.unit);
  }
  header += '\n';
  // Rows of the run this one continues (a restart), up to the restart time.
  std::string kept;
  if (keep_until > -std::numeric_limits<double>::infinity()) {
    std::ifstream old(file_);
    std::string line;
    if (old && std::getline(old, line) && line + '\n' == header)
      while (std::getline(old, line)) {
        double t = 0.0;
        const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), t);
        if (ec != std::errc() || end == line.data() || t > keep_until)
          break;
        kept += line;
        kept += '\n';
      }
  }
  out_.reset(std::fopen(file_.c_str(), "w"));
  if (!out_)
    cannot_write(file_, errno);
  if (std::fputs(header.c_str(), out_.get()) < 0 || std::fputs(kept.c_str(), out_.get()) < 0 ||
      std::fflush(out_.get()) != 0)
    cannot_write(file_, errno);
  whole_size_ = header.size() + kept.size();
}

void TimeSeriesCsv::row(std::span<const double> values) {
  CHUTE_REQUIRE(values.size() == columns_.size(), "a time-series row has one value per column");
  line_.clear();
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0)
      line_ += ',';
    fmt::format_to(std::back_inserter(line_), "{:.10g}", values[k]);
  }
  line_ += '\n';
  if (!out_)
    throw InputError("output",
                     fmt::format("cannot write '{}': an earlier row failed", file_.string()));
  if (std::fputs(line_.c_str(), out_.get()) < 0 || std::fflush(out_.get()) != 0) {
    // Part of the row may have reached the file (a file-size limit, a full disk): cut the file
    // back to its complete rows, and stop writing to it (the buffered rest must not follow).
    const int error = errno;
    out_.reset();
    std::error_code ignored;
    std::filesystem::resize_file(file_, whole_size_, ignored);
    cannot_write(file_, error);
  }
  whole_size_ += line_.size();
}

} // namespace chute::dem
