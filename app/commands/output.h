#pragma once
// Writing a report: the table or JSON on stdout, and every file into the output folder.

#include "app/commands/commands.h"
#include "app/report/material_report.h"

namespace chute::app {

/// Prints `report` (text or JSON per options) and, with -o, writes <command>.json, <command>.txt
/// and the report's files into the folder, creating it. Throws InputError if the folder cannot be
/// made.
void emit(const Report& report, const std::string& command, const CommonOptions& options,
          nlohmann::json header);

} // namespace chute::app
