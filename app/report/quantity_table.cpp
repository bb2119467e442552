#include "app/report/quantity_table.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

namespace chute::app {
namespace {

std::string format_number(double si, const Column& c) {
  if (std::isinf(si))
    return si > 0 ? "inf" : "-inf";
  if (std::isnan(si))
    throw InternalError(fmt::format("report column '{}' got NaN", c.key));
  double v = c.dimension ? units::from_si(si, c.unit, *c.dimension) : si;
  if (v == 0.0)
    v = 0.0; // no "-0" in tables

  return fmt::format("{:.{}g}", v, c.precision);
}

// Every dimension of core/units, for finding a row's unit by its symbol (extend with the enum).
constexpr std::array all_dimensions{units::Dimension::length,
                                    units::Dimension::area,
                                    units::Dimension::mass,
                                    units::Dimension::time,
                                    units::Dimension::velocity,
                                    units::Dimension::acceleration,
                                    units::Dimension::density,
                                    units::Dimension::stress,
                                    units::Dimension::force,
                                    units::Dimension::mass_flow,
                                    units::Dimension::angle,
                                    units::Dimension::fraction,
                                    units::Dimension::surface_energy,
                                    units::Dimension::viscosity,
                                    units::Dimension::angular_velocity,
                                    units::Dimension::areal_density};

} // namespace

std::string machine_key(const std::string& name) {
  std::string key;
  bool gap = false;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) != 0) {
      if (gap && !key.empty())
        key += '_';
      key += static_cast<char>(std::tolower(c));
      gap = false;
    } else
      gap = true;
  }
  return key;
}

std::optional<SiConversion> si_conversion(const std::string& symbol) {
  for (const auto dimension : all_dimensions)
    for (const auto& u : units::units_of(dimension))
      if (u.symbol == symbol)
        return SiConversion{std::string(units::si_symbol(dimension)), u.to_si};
  return std::nullopt;
}

namespace {

/// A whole string that is a finite number ("4.5", "-0.46", "1.116e+04"), else nothing.
std::optional<double> number_in(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::string header_of(const Column& c) {
  return c.unit.empty() || c.unit == "-" ? c.header : fmt::format("{} [{}]", c.header, c.unit);
}

} // namespace

void Table::add_row(std::vector<Cell> row) {
  CHUTE_REQUIRE(row.size() == columns.size(), "table row width differs from the columns");
  rows.push_back(std::move(row));
}

std::string Table::cell_text(const Cell& cell, std::size_t column) const {
  if (const auto* d = std::get_if<double>(&cell))
    return format_number(*d, columns.at(column));
  if (const auto* s = std::get_if<std::string>(&cell))
    return *s;
  return "-";
}

bool Table::is_number(const Cell& cell) {
  if (std::holds_alternative<double>(cell))
    return true;
  if (const auto* s = std::get_if<std::string>(&cell))
    return number_in(*s).has_value() || *s == "-" || *s == "inf" || *s == "-inf";
  return true; // "-": no value, aligned with the numbers of its column
}

std::string Table::to_text() const {
  std::vector<std::vector<std::string>> grid;
  std::vector<std::string> head, prov;
  for (const auto& c : columns) {
    head.push_back(header_of(c));
    prov.push_back(c.provenance ? std::string(tag(*c.provenance)) : "");
  }
  grid.push_back(head);
  grid.push_back(prov);
  for (const auto& row : rows) {
    std::vector<std::string> line;
    for (std::size_t i = 0; i < row.size(); ++i)
      line.push_back(cell_text(row[i], i));
    grid.push_back(line);
  }
  std::vector<std::size_t> width(columns.size(), 0);
  for (const auto& line : grid)
    for (std::size_t i = 0; i < line.size(); ++i)
      width[i] = std::max(width[i], line[i].size());
  std::string out = title + "\n";
  for (std::size_t r = 0; r < grid.size(); ++r) {
    for (std::size_t i = 0; i < grid[r].size(); ++i) {
      const bool left = r > 1 && !columns[i].dimension && !columns[i].provenance;
      out += "  ";
      out += left ? fmt::format("{:<{}}", grid[r][i], width[i])
                  : fmt::format("{:>{}}", grid[r][i], width[i]);
    }
    out += "\n";
    if (r == 1) {
      std::size_t total = 0;
      for (const auto w : width)
        total += w + 2;
      out += "  " + std::string(total - 2, '-') + "\n";
    }
  }
  return out;
}

nlohmann::json Table::to_json() const {
  // The per-row unit column, if this table has one (see Cell).
  std::optional<std::size_t> unit_column;
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].key == "unit" && !columns[i].dimension && !columns[i].provenance)
      unit_column = i;

  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : rows) {
    // This row's unit: SI symbol and factor, or the symbol as given when core/units lacks it.
    std::optional<std::string> unit_given;
    std::optional<SiConversion> unit;
    if (unit_column)
      if (const auto* u = std::get_if<std::string>(&row[*unit_column])) {
        unit_given = *u;
        unit = si_conversion(*u);
      }
    const std::string row_unit_symbol = unit ? unit->si_symbol : unit_given.value_or("-");

    nlohmann::json obj = nlohmann::json::object();
    for (std::size_t i = 0; i < row.size(); ++i) {
      const Column& c = columns[i];
      const bool in_row_unit = unit_column && i != *unit_column && !c.dimension;
      if (unit_column && i == *unit_column) {
        obj[c.key] = row_unit_symbol;
        continue;
      }
      std::optional<double> number;
      if (const auto* d = std::get_if<double>(&row[i]))
        number = *d;
      else if (const auto* s = std::get_if<std::string>(&row[i])) {
        if (in_row_unit && c.key == "value")
          number = number_in(*s);
        if (!number) {
          obj[c.key] = in_row_unit && c.key == "value" && *s == "-" ? nlohmann::json(nullptr)
                                                                    : nlohmann::json(*s);
          continue;
        }
      }
      if (number && in_row_unit && unit)
        *number *= unit->to_si;
      if (!c.dimension && !c.provenance) {
        obj[c.key] =
            number && std::isfinite(*number) ? nlohmann::json(*number) : nlohmann::json(nullptr);
        continue;
      }
      nlohmann::json q;
      if (number && std::isfinite(*number))
        q["value"] = *number;
      else {
        q["value"] = nullptr;
        if (number)
          q["note"] = *number > 0 ? "infinite" : "negative infinite";
      }
      q["unit"] = c.dimension ? std::string(units::si_symbol(*c.dimension))
                              : (in_row_unit ? row_unit_symbol : "-");
      if (c.provenance)
        q["provenance"] = std::string(tag(*c.provenance));
      obj[c.key] = q;
    }
    out.push_back(obj);
  }
  return out;
}

} // namespace chute::app
