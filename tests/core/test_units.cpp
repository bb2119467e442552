#include "core/errors.h"
#include "core/units.h"

#include <doctest/doctest.h>

#include <numbers>

using chute::InputError;
using namespace chute::units;

TEST_SUITE("core.units") {
  TEST_CASE("values convert to SI once, per dimension") {
    CHECK(parse("4.5 m/s", Dimension::velocity, "k") == doctest::Approx(4.5));
    CHECK(parse("8000 t/h", Dimension::mass_flow, "k") == doctest::Approx(8000.0 / 3.6));
    CHECK(parse("1250 mm", Dimension::length, "k") == doctest::Approx(1.25));
    CHECK(parse("2.1 t/m^3", Dimension::density, "k") == doctest::Approx(2100.0));
    CHECK(parse("28 deg", Dimension::angle, "k") == doctest::Approx(28.0 * std::numbers::pi / 180));
    CHECK(parse("8.5 %", Dimension::fraction, "k") == doctest::Approx(0.085));
    CHECK(parse("-1.5e3Pa", Dimension::stress, "k") == doctest::Approx(-1500.0));
    CHECK(parse("  3 kPa  ", Dimension::stress, "k") == doctest::Approx(3000.0));
  }

  TEST_CASE("from_si inverts to_si for every unit in the table") {
    for (const auto d : {Dimension::length, Dimension::stress, Dimension::density, Dimension::angle,
                         Dimension::mass_flow, Dimension::fraction}) {
      for (const auto& u : units_of(d)) {
        CAPTURE(u.symbol);
        CHECK(from_si(to_si(7.25, u.symbol, d, "k"), u.symbol, d) == doctest::Approx(7.25));
      }
    }
  }

  TEST_CASE("bad values are InputErrors that name the key and what was expected") {
    auto message = [](const char* text, Dimension d) {
      try {
        parse(text, d, "ore.bulk_density");
      } catch (const InputError& e) {
        CHECK(e.key() == "ore.bulk_density");
        return std::string(e.what());
      }
      FAIL("no InputError for " << text);
      return std::string();
    };
    CHECK(message("2100", Dimension::density).find("has no unit") != std::string::npos);
    CHECK(message("2.1 m/s", Dimension::density).find("which is a velocity") != std::string::npos);
    CHECK(message("2.1 tonnes", Dimension::density).find("unknown unit") != std::string::npos);
    CHECK(message("nan kg/m^3", Dimension::density).find("not finite") != std::string::npos);
    CHECK(message("inf kg/m^3", Dimension::density).find("not finite") != std::string::npos);
    CHECK(message("heavy", Dimension::density).find("not a number") != std::string::npos);
    CHECK(message("", Dimension::density).find("empty") != std::string::npos);
    CHECK(message("1e999 kg/m^3", Dimension::density).find("range") != std::string::npos);
    CHECK(message("2.1 kg/m^3", Dimension::stress).find("kPa") != std::string::npos);
  }
}
