#include "app/report/quantity_table.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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

std::string header_of(const Column& c) {
  return c.unit.empty() || c.unit == "-" ? c.header : fmt::format("{} [{}]", c.header, c.unit);
}

} // namespace

void Table::add_row(std::vector<Cell> row) {
  CHUTE_REQUIRE(row.size() == columns.size(), "table row width differs from the columns");
  rows.push_back(std::move(row));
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
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (const auto* d = std::get_if<double>(&row[i]))
        line.push_back(format_number(*d, columns[i]));
      else if (const auto* s = std::get_if<std::string>(&row[i]))
        line.push_back(*s);
      else
        line.push_back("-");
    }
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
      out += i ? "  " : "  ";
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
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json obj = nlohmann::json::object();
    for (std::size_t i = 0; i < row.size(); ++i) {
      const Column& c = columns[i];
      if (const auto* s = std::get_if<std::string>(&row[i])) {
        obj[c.key] = *s;
        continue;
      }
      const auto* d = std::get_if<double>(&row[i]);
      if (!c.dimension && !c.provenance) {
        obj[c.key] = d ? nlohmann::json(*d) : nlohmann::json(nullptr);
        continue;
      }
      nlohmann::json q;
      if (d && std::isfinite(*d))
        q["value"] = *d;
      else {
        q["value"] = nullptr;
        if (d)
          q["note"] = *d > 0 ? "infinite" : "negative infinite";
      }
      q["unit"] = c.dimension ? std::string(units::si_symbol(*c.dimension)) : "-";
      if (c.provenance)
        q["provenance"] = std::string(tag(*c.provenance));
      obj[c.key] = q;
    }
    out.push_back(obj);
  }
  return out;
}

} // namespace chute::app
