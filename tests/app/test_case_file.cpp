#include "app/case_file.h"
#include "core/errors.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace chute::app;

namespace {

// A case file unique to this process: ctest runs the test cases in parallel processes.
struct TempCase {
  std::string path;
  explicit TempCase(const std::string& yaml) {
    static int counter = 0;
    path = "/tmp/chute_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
           "_test_case_file.yaml";
    std::ofstream(path) << yaml;
  }
  ~TempCase() { std::remove(path.c_str()); }
};

const char* valid_case = R"(case:
  name: minimal
ore:
  name: test ore
  samples:
    - moisture_content: 8 %
      bulk_density: 2.1 t/m^3
      shear_tests:
        - pre_shear: [6 kPa, 4.6 kPa]
          shear_points: [[1.5 kPa, 1.9 kPa], [3 kPa, 2.9 kPa], [4.5 kPa, 3.8 kPa]]
      wall_tests:
        ceramic:
          wall_friction_angle: 24 deg
          wall_adhesion: 300 Pa
liners:
  - name: ceramic
)";

std::string error_of(const std::string& yaml) {
  TempCase file(yaml);
  SourceMap source;
  try {
    read_case_file(file.path, source);
  } catch (const chute::InputError& e) {
    return source.locate(e.key(), e.what());
  }
  return "no error";
}

} // namespace

TEST_SUITE("app.case_file") {
  TEST_CASE("a valid case converts every unit to SI") {
    TempCase file(valid_case);
    SourceMap source;
    const CaseFile c = read_case_file(file.path, source);
    REQUIRE(c.material.ores.size() == 1);
    const auto& s = c.material.ores[0].samples.at(0);
    CHECK(s.bulk_density == doctest::Approx(2100.0));
    CHECK(s.moisture_content == doctest::Approx(0.08));
    CHECK(s.shear_tests.at(0).pre_shear.tau == doctest::Approx(4600.0));
    CHECK(s.walls.at(0).given_tau_wa.value() == doctest::Approx(300.0));
    CHECK(c.name == "minimal");
  }

  TEST_CASE("errors carry file, line and key path") {
    std::string yaml = valid_case;
    yaml.replace(yaml.find("2.1 t/m^3"), 9, "-1900 kg/m^3");
    const std::string e = error_of(yaml);
    CHECK(e.find("test_case_file.yaml:7: ore.samples[0].bulk_density = -1900 kg/m^3 is out of "
                 "range (expected 100 kg/m^3 to 2e+04 kg/m^3)") != std::string::npos);
  }

  TEST_CASE("inputs beyond their physical range are refused naming the key and the range") {
    // docs/case-file.md, "Physical ranges": a belt kilometres wide or a shear point of 1e300 kPa
    // is a slip, not a case (they reached the reports as ff_c = inf or a NaN).
    std::string yaml = valid_case;
    yaml.replace(yaml.find("2.1 t/m^3"), 9, "1e300 kg/m^3");
    CHECK(error_of(yaml).find("ore.samples[0].bulk_density = 1e+300 kg/m^3 is out of range "
                              "(expected 100 kg/m^3 to 2e+04 kg/m^3)") != std::string::npos);
    yaml = valid_case;
    yaml.replace(yaml.find("[1.5 kPa, 1.9 kPa]"), 18, "[1e300 kPa, 1.9 kPa]");
    CHECK(error_of(yaml).find("shear_points[0] = 1e+303 Pa is out of range (expected normal "
                              "stress > 0 Pa (compression positive) and <= 1e+06 Pa") !=
          std::string::npos);
  }

  TEST_CASE("unknown keys suggest the closest known key") {
    std::string yaml = valid_case;
    yaml.replace(yaml.find("bulk_density"), 12, "bulk_densty");
    const std::string e = error_of(yaml);
    CHECK(e.find(":7: ore.samples[0].bulk_densty is not a known key; did you mean "
                 "'bulk_density'?") != std::string::npos);
  }

  TEST_CASE("a duplicated key is an error, not a silent overwrite") {
    std::string yaml = valid_case;
    yaml.replace(yaml.find("  name: test ore"), 16, "  name: test ore\n  name: other");
    CHECK(error_of(yaml).find("ore.name appears twice") != std::string::npos);
  }

  TEST_CASE("both ore and ores is ambiguous") {
    std::string yaml = std::string(valid_case) + "ores: []\n";
    CHECK(error_of(yaml).find("ores is given together with ore") != std::string::npos);
  }

  TEST_CASE("the shipped examples read and validate") {
    for (const char* ex :
         {"01_ucid_characterisation", "02_lcid_characterisation", "03_three_ores"}) {
      CAPTURE(ex);
      SourceMap source;
      const CaseFile c =
          read_case_file(std::string(CHUTE_SOURCE_DIR) + "/examples/" + ex + "/case.yaml", source);
      CHECK_FALSE(c.material.ores.empty());
      CHECK(c.material.liners.size() == 3);
    }
  }
}

TEST_CASE("source map aliases: an error keyed by name finds the line of its value") {
  chute::app::SourceMap source;
  source.record("dem.species", 13);
  source.record("dem.species[0]", 14);
  source.record("dem.species[0].name", 14);
  source.record("dem.species[0].poisson_ratio", 17);
  source.record("dem.species[0]x", 30); // another key that only starts alike
  source.alias("dem.species[0]", "dem.species[ore]");
  CHECK(source.line_of("dem.species[ore].poisson_ratio") == 17);
  CHECK(source.line_of("dem.species[ore].density") == 14); // not given: the item's line
  CHECK(source.line_of("dem.species[orex]") == 13);        // no alias: the section's line
  CHECK(source.line_of("dem.species[ore]x") == 13);
}

TEST_CASE("a DEM error keyed by species name points at the line of the bad value") {
  const std::string file =
      std::string(CHUTE_SOURCE_DIR) + "/tests/cases/malformed_dem/05_poisson_ratio_0_6.yaml";
  chute::app::SourceMap source;
  // The dem section's materials are checked as it is read (for every command, issue 17): the
  // key the DEM checks use, and the line of `poisson_ratio: 0.6 -` in that file.
  try {
    (void)chute::app::read_case_file(file, source);
    FAIL("a Poisson ratio of 0.6 was read");
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "dem.species[ore].poisson_ratio");
  }
  CHECK(source.line_of("dem.species[ore].poisson_ratio") == 17);
  CHECK(source.line_of("dem.interactions[ore,steel].friction") ==
        source.line_of("dem.interactions[steel,ore].friction"));
}
