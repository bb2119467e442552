#include "app/commands/output.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace chute::app {
namespace {

void write_file(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
  if (!out)
    throw InputError("-o", fmt::format("= '{}': cannot write this file", path.string()));
}

} // namespace

void emit(const Report& report, const std::string& command, const CommonOptions& options,
          nlohmann::json header) {
  namespace fs = std::filesystem;
  // The output folder first: a bad -o fails before anything is printed.
  const fs::path dir(options.output_dir);
  if (!options.output_dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw InputError("-o", fmt::format("= '{}': cannot create this output folder ({})",
                                         options.output_dir, ec ? ec.message() : "not a folder"));
  }
  nlohmann::json json = std::move(header);
  json.update(report.to_json());
  const std::string text = report.to_text();
  if (options.json)
    std::cout << json.dump(2) << "\n";
  else
    std::cout << text;
  if (options.output_dir.empty())
    return;
  write_file(dir / (command + ".json"), json.dump(2) + "\n");
  write_file(dir / (command + ".txt"), text);
  for (const auto& [name, content] : report.files)
    write_file(dir / name, content);
  if (!options.json)
    std::cout << fmt::format("wrote {} file(s) to {}\n", report.files.size() + 2,
                             options.output_dir);
}

} // namespace chute::app
