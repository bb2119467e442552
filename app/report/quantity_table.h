#pragma once
// Result tables that render both as aligned text and as JSON. A column fixes the quantity's
// dimension, display unit and provenance; cells hold SI values (or text), so JSON always carries
// SI numbers with their unit and provenance tag, and the text table shows engineering units.

#include "core/provenance.h"
#include "core/units.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace chute::app {

struct Column {
  Column(std::string key_, std::string header_, std::optional<units::Dimension> dimension_ = {},
         std::string unit_ = "", std::optional<Provenance> provenance_ = {}, int precision_ = 4)
      : key(std::move(key_)), header(std::move(header_)), dimension(dimension_),
        unit(std::move(unit_)), provenance(provenance_), precision(precision_) {}
  std::string key;                           ///< JSON field name (snake_case)
  std::string header;                        ///< symbol shown in the text table
  std::optional<units::Dimension> dimension; ///< empty: text or a plain number
  std::string unit; ///< display unit (must be in the dimension's table); "" for plain numbers
  std::optional<Provenance> provenance; ///< empty for labels
  int precision = 4;                    ///< significant digits in the text table
};

/// A value in SI, a text label, or nothing (not applicable). A non-finite number is printed as
/// "inf" and written to JSON as null with a note, never as NaN.
///
/// Rows with their own unit: a table with a text column keyed "unit" (a summary of named
/// quantities, the design constraints, the DEM comparison) holds each row's numbers in the unit
/// that row names ("deg", "mm", "t/h"), in its columns without a dimension; the column keyed
/// "value" may hold them as already formatted text ("4.5"). The text table shows them as they
/// are; JSON converts them to SI numbers and writes the SI unit ("rad", "m", "kg/s") in the row's
/// "unit" field and in each quantity object, so every JSON number is SI with its unit. A unit
/// outside core/units' table ("stations", "m^2/s^2") is kept as given; text that is no number
/// stays text, and "-" (no value) becomes null. Formatted text carries only its printed digits;
/// a double cell keeps full precision.
using Cell = std::variant<std::monostate, double, std::string>;

struct Table {
  Table(std::string key_, std::string title_, std::vector<Column> columns_)
      : key(std::move(key_)), title(std::move(title_)), columns(std::move(columns_)) {}
  std::string key;
  std::string title;
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;

  void add_row(std::vector<Cell> row);
  /// A cell as the text and HTML tables show it: in the column's display unit, "-" when empty.
  std::string cell_text(const Cell& cell, std::size_t column) const;
  /// True for a number (or no value, or formatted digits): right-aligned in the tables.
  static bool is_number(const Cell& cell);
  std::string to_text() const;
  nlohmann::json to_json() const;
};

/// A display unit's SI symbol and factor, as far as core/units knows the unit ("deg": "rad",
/// pi/180); nothing for a unit outside its table.
struct SiConversion {
  std::string si_symbol;
  double to_si = 1.0;
};
std::optional<SiConversion> si_conversion(const std::string& symbol);

/// A JSON key from a name: lower case, every run of other characters one underscore ("exit
/// speed" -> "exit_speed", "thickness at the lip" -> "thickness_at_the_lip").
std::string machine_key(const std::string& name);

/// Convenience: an optional SI value as a cell.
inline Cell cell(const std::optional<double>& v) {
  return v ? Cell(*v) : Cell(std::monostate{});
}

} // namespace chute::app
