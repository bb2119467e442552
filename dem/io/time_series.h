#pragma once
// A CSV time series (docs/dem/output-and-export.md): one header line "name [unit],...", then one
// row per call, each flushed at once so a running or killed simulation leaves a readable file; a
// row that cannot be written whole is cut off again, so the file holds complete rows only.
// Values are written with 10 significant digits (%.10g).

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace chute::dem {

/// One CSV column: its name and unit ("-" for a count or a ratio). An empty unit writes the name
/// alone.
struct Column {
  std::string name;
  std::string unit;
};

class TimeSeriesCsv {
public:
  /// Creates (truncates) `file` and writes the header. Throws InputError("output", ...) if it
  /// cannot be written. Names and units must not contain commas, quotes or line breaks.
  TimeSeriesCsv(const std::filesystem::path& file, std::vector<Column> columns);
  /// Continues a restarted run's series: keeps the rows of an existing `file` with the same
  /// header whose first value is at most `keep_until` (the restart time) and appends from there;
  /// starts afresh when there is no such file.
  TimeSeriesCsv(std::filesystem::path file, std::vector<Column> columns, double keep_until);

  /// Writes one row; `values` has one entry per column. Throws InputError("output", ...) if it
  /// cannot be written whole, after cutting the file back to its complete rows; every later row
  /// throws too.
  void row(std::span<const double> values);

  const std::vector<Column>& columns() const { return columns_; }
  const std::filesystem::path& path() const { return file_; }

private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::filesystem::path file_;
  std::vector<Column> columns_;
  std::unique_ptr<std::FILE, Closer> out_;
  std::string line_;
  std::size_t whole_size_ = 0; ///< bytes of the header and the complete rows written
};

} // namespace chute::dem
