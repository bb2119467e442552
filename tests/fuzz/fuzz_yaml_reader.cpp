// libFuzzer target: the case-file reader (app/yaml_reader.cpp). The input is written to a case file
// and loaded; every node is then read as the case-file code reads values (entries, items, text,
// numbers, quantities with units, vectors, choices). Each step may throw chute::Error (an
// InputError naming the key): anything else (a crash, a sanitizer report, a YAML exception
// escaping the reader, a hang past -timeout) is a fault.

#include "app/yaml_reader.h"
#include "core/errors.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace {

using chute::units::Dimension;

template <class F> void guarded(F&& f) {
  try {
    f();
  } catch (const chute::Error&) {
  }
}

void walk(const chute::app::YamlNode& node, int depth) {
  if (depth > 64)
    return;
  if (node.is_map()) {
    guarded([&] { node.allow_only({"name", "ore", "liners", "dem", "samples"}); });
    guarded([&] {
      for (const auto& [key, value] : node.entries())
        walk(value, depth + 1);
    });
    guarded([&] { (void)node.optional_quantity("d50", Dimension::length); });
    return;
  }
  if (node.is_sequence()) {
    guarded([&] {
      for (const auto& item : node.items())
        walk(item, depth + 1);
    });
    guarded([&] { (void)node.quantity3(Dimension::length); });
    guarded([&] { (void)node.numbers3(); });
    return;
  }
  guarded([&] { (void)node.text(); });
  guarded([&] { (void)node.number(); });
  guarded([&] { (void)node.quantity(Dimension::stress); });
  guarded([&] { (void)node.quantity(Dimension::fraction); });
  guarded([&] { (void)node.choice({"linear", "warren_spring"}); });
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  // One case file per process, rewritten for every input; includes resolve beside it.
  static const std::string file = "/tmp/chute_fuzz_" + std::to_string(::getpid()) + ".yaml";
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr)
    return 0;
  std::fwrite(bytes, 1, size, f);
  std::fclose(f);
  chute::app::SourceMap source;
  guarded([&] { walk(chute::app::load_case_file(file, source), 0); });
  return 0;
}
