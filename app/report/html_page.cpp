#include "app/report/html_page.h"

#include "core/xml_escape.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <ctime>

namespace chute::app {

std::string_view provenance_meaning(Provenance p) {
  switch (p) {
  case Provenance::standard:
    return "standard mechanics";
  case Provenance::published:
    return "form read in a published source";
  case Provenance::published_rederived:
    return "published result, re-derived and checked here";
  case Provenance::derived:
    return "derived by this project (calibrate)";
  case Provenance::placeholder:
    return "thesis form not found: documented stand-in";
  case Provenance::measured:
    return "given in the case file";
  }
  return "";
}

namespace {

constexpr const char* style = R"css(
body{font-family:sans-serif;max-width:1200px;margin:1.5em auto;padding:0 1em;color:#222;
  font-size:14px;line-height:1.35}
h1{font-size:22px;margin:0.2em 0 0.4em}
h2{font-size:17px;margin:1.2em 0 0.4em;border-bottom:1px solid #ccc}
dl.meta{display:grid;grid-template-columns:max-content auto;gap:2px 14px;margin:0.5em 0;
  font-size:13px}
dl.meta dt{color:#555}
dl.meta dd{margin:0}
.warnings{border:2px solid #c60;background:#fff4e5;padding:0.3em 1em;margin:1em 0}
.warnings h2{margin:0.3em 0;color:#a40;border:none}
.scroll{overflow-x:auto}
table{border-collapse:collapse;font-size:12px;margin:0.3em 0 1.4em}
caption{text-align:left;font-weight:bold;font-size:14px;padding:0.3em 0}
th,td{border:1px solid #ccc;padding:2px 6px;vertical-align:top}
thead th{background:#f0f0f0;text-align:center}
thead tr.unit th,thead tr.prov th{font-weight:normal;font-size:11px;color:#444;background:#f8f8f8}
td.n{text-align:right;white-space:nowrap;font-variant-numeric:tabular-nums}
td.t{text-align:left}
abbr{text-decoration:none}
figure{margin:1em 0;break-inside:avoid;page-break-inside:avoid}
figure svg{max-width:100%;height:auto}
figcaption{font-size:13px;color:#555}
@page{size:A4;margin:14mm 12mm}
@media print{
  body{max-width:none;margin:0;padding:0;font-size:11px}
  section.page{break-before:page;page-break-before:always}
  .scroll{overflow:visible}
  table{font-size:9px;width:100%}
  th,td{padding:1px 3px;overflow-wrap:anywhere}
  td.n{white-space:normal}
  thead{display:table-header-group}
  tr,.warnings{break-inside:avoid;page-break-inside:avoid}
  h2,caption{break-after:avoid;page-break-after:avoid}
  figure svg{max-height:240mm}
}
)css";

std::string list(const std::vector<std::string>& items) {
  std::string out = "<ul>\n";
  for (const auto& s : items)
    out += "<li>" + html_escape(s) + "</li>\n";
  return out + "</ul>\n";
}

} // namespace

std::string html_escape(const std::string& s) {
  return xml_escape(s);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> buffer{};
  std::strftime(buffer.data(), buffer.size(), "%Y-%m-%d %H:%M UTC", &utc);
  return buffer.data();
}

std::string html_table(const Table& t) {
  std::string out = fmt::format("<div class=\"scroll\"><table id=\"{}\">\n<caption>{}</caption>\n"
                                "<thead>\n<tr>",
                                html_escape(t.key), html_escape(t.title));
  for (const auto& c : t.columns)
    out += "<th>" + html_escape(c.header) + "</th>";
  out += "</tr>\n";
  // The units and provenance rows, unless no column has one (a table whose rows carry their own
  // unit and provenance in columns).
  const bool has_units = std::any_of(t.columns.begin(), t.columns.end(), [](const Column& c) {
    return !c.unit.empty() && c.unit != "-";
  });
  const bool has_provenance = std::any_of(t.columns.begin(), t.columns.end(),
                                          [](const Column& c) { return c.provenance.has_value(); });
  if (has_units) {
    out += "<tr class=\"unit\">";
    for (const auto& c : t.columns)
      out += "<th>" + (c.unit.empty() || c.unit == "-" ? std::string() : html_escape(c.unit)) +
             "</th>";
    out += "</tr>\n";
  }
  if (has_provenance) {
    out += "<tr class=\"prov\">";
    for (const auto& c : t.columns)
      out += c.provenance ? fmt::format("<th><abbr title=\"{}\">{}</abbr></th>",
                                        provenance_meaning(*c.provenance), tag(*c.provenance))
                          : std::string("<th></th>");
    out += "</tr>\n";
  }
  out += "</thead>\n<tbody>\n";
  // Numbers right-aligned; "no value" ("-") with the numbers in a column of numbers, else left.
  std::vector<bool> numeric(t.columns.size(), true);
  for (const auto& row : t.rows)
    for (std::size_t i = 0; i < row.size(); ++i)
      numeric[i] = numeric[i] && Table::is_number(row[i]);
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string text = t.cell_text(row[i], i);
      const bool right = Table::is_number(row[i]) && (numeric[i] || text != "-");
      out += fmt::format("<td class=\"{}\">{}</td>", right ? "n" : "t", html_escape(text));
    }
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table></div>\n";
}

std::string HtmlPage::str() const {
  std::string out = fmt::format("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                                "<title>{}</title>\n<style>{}</style></head><body>\n",
                                html_escape(title), style);
  out += "<header>\n<h1>" + html_escape(title) + "</h1>\n<dl class=\"meta\">\n";
  const auto meta = [&](const char* name, const std::string& value) {
    if (!value.empty())
      out += fmt::format("<dt>{}</dt><dd>{}</dd>\n", name, html_escape(value));
  };
  meta("case", case_name);
  if (!case_files.empty())
    meta("case file", case_files.front());
  for (std::size_t i = 1; i < case_files.size(); ++i)
    meta("included", case_files[i]);
  meta("command", command);
  meta("version", version);
  meta("written", date);
  out += "</dl>\n</header>\n";
  if (!warnings.empty())
    out += "<section class=\"warnings\">\n<h2>Warnings</h2>\n" + list(warnings) + "</section>\n";
  if (!summary.empty())
    out += "<section class=\"summary\">\n<h2>Summary</h2>\n" + list(summary) + "</section>\n";
  if (!inputs.empty()) {
    out += "<section class=\"inputs\">\n<h2>Inputs</h2>\n";
    for (const Table* t : inputs)
      out += html_table(*t);
    out += "</section>\n";
  }
  if (!figures.empty()) {
    out += "<section class=\"page figures\">\n<h2>Plots</h2>\n";
    for (const auto& [caption, svg] : figures)
      out +=
          "<figure>\n" + svg + "<figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
    out += "</section>\n";
  }
  if (!tables.empty()) {
    out += "<section class=\"page results\">\n<h2>Results</h2>\n";
    for (const Table* t : tables)
      out += html_table(*t);
    out += "</section>\n";
  }
  if (!notes.empty())
    out += "<section class=\"notes\">\n<h2>Notes</h2>\n" + list(notes) + "</section>\n";
  out += "</body></html>\n";
  return out;
}

} // namespace chute::app
