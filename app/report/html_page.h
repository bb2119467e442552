#pragma once
// A one-page HTML report: title, verdict lines, the SVG pictures inline and the tables, in one
// self-contained file (no scripts, no external assets) that opens in any browser and prints well.

#include "app/report/quantity_table.h"

#include <string>
#include <utility>
#include <vector>

namespace chute::app {

struct HtmlPage {
  std::string title;
  std::vector<std::string> summary;                         ///< verdict lines shown first
  std::vector<std::pair<std::string, std::string>> figures; ///< (caption, SVG document)
  std::vector<const Table*> tables;
  std::vector<std::string> notes; ///< warnings and provenance notes at the end

  std::string str() const;
};

/// Text with &, <, > and " escaped for HTML.
std::string html_escape(const std::string& s);

} // namespace chute::app
