#include "app/report/html_page.h"

#include "core/xml_escape.h"

#include <fmt/format.h>

namespace chute::app {

std::string html_escape(const std::string& s) {
  return xml_escape(s);
}

std::string HtmlPage::str() const {
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0}</title>\n"
      "<style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}}"
      "table{{border-collapse:collapse;font-size:12px;margin:0.5em 0 1.5em}}"
      "td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}"
      "th{{background:#f3f3f3}}td.t{{text-align:left}}figure{{margin:1em 0}}"
      "figcaption{{font-size:13px;color:#555}}.sum li{{margin:0.2em 0}}</style></head><body>\n"
      "<h1>{0}</h1>\n",
      html_escape(title));
  if (!summary.empty()) {
    out += "<ul class=\"sum\">\n";
    for (const auto& s : summary)
      out += "<li>" + html_escape(s) + "</li>\n";
    out += "</ul>\n";
  }
  for (const auto& [caption, svg] : figures)
    out += "<figure>" + svg + "<figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
  for (const Table* t : tables) {
    out += "<h2>" + html_escape(t->title) + "</h2>\n";
    // The text rendering already formats every cell in display units; reuse it row by row.
    const std::string text = t->to_text();
    out += "<pre style=\"font-size:11px\">" + html_escape(text) + "</pre>\n";
  }
  if (!notes.empty()) {
    out += "<h2>Notes</h2><ul>\n";
    for (const auto& n : notes)
      out += "<li>" + html_escape(n) + "</li>\n";
    out += "</ul>\n";
  }
  out += "</body></html>\n";
  return out;
}

} // namespace chute::app
