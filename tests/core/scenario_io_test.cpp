// Scenario files: round trip, strict keys, range errors naming the field.
#include <catch2/catch.hpp>

#include "core/input_error.hpp"
#include "core/environment.hpp"
#include "core/scenario_io.hpp"

using vibcon::InputError;
using Catch::Matchers::Contains;

TEST_CASE("the shipped default scenario reads as the paper's set-up") {
  const auto s = vibcon::read_scenario_file("data/scenarios/paper.toml");
  CHECK(s.trough.fins.tan_alpha() == 2.0);
  CHECK(s.drive.frequency_hz() == 40.0);
  CHECK(s.environment.gravity_m_s2 == 9.8);
  CHECK(vibcon::scenario_hash(s) == vibcon::scenario_hash(vibcon::paper_scenario()));
  CHECK(vibcon::read_scenario_file("data/scenarios/moon.toml").environment.gravity_m_s2 == 1.62);
}

TEST_CASE("scenario TOML round-trips") {
  auto s = vibcon::read_scenario_text("[drive]\namplitude_mm = 0.25\n[fins]\nprofile = \"smooth\"\n",
                                      "inline");
  const auto back = vibcon::read_scenario_text(vibcon::scenario_to_toml(s), "roundtrip");
  CHECK(vibcon::scenario_hash(back) == vibcon::scenario_hash(s));
  CHECK(back.trough.fins.is_smooth());
}

TEST_CASE("misspelled keys and bad values are errors naming the field") {
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[drive]\namplitud_mm = 0.4\n", "f.toml"),
                    Contains("drive.amplitud_mm") && Contains("amplitude_mm"));
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[drive]\namplitude_mm = -1\n", "f.toml"),
                    Contains("drive.amplitude_mm") && Contains("[1e-06, 100]"));
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[trough]\nincline_deg = 95\n", "f.toml"),
                    Contains("trough.incline_deg"));
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[material]\nrestitution_pw = 1.5\n", "f.toml"),
                    Contains("material.restitution_pw") && Contains("[0, 1]"));
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[bogus]\nx = 1\n", "f.toml"), Contains("bogus"));
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[drive]\nfrequency_hz = nan\n", "f.toml"),
                    Contains("frequency_hz"));
  CHECK_THROWS_AS(vibcon::read_scenario_file("/nonexistent/x.toml"), InputError);
}

TEST_CASE("planet names are case-insensitive, and an unknown one lists the planets") {
  CHECK(vibcon::environment_for_planet("Moon").gravity_m_s2 == 1.62);
  CHECK(vibcon::environment_for_planet("MARS").gravity_m_s2 == 3.71);
  CHECK(vibcon::environment_for_planet("Moon").planet == "moon");
  CHECK_THROWS_WITH(vibcon::environment_for_planet("Jupiter"), Catch::Contains("earth, moon, mars"));
  CHECK(vibcon::read_scenario_text("[environment]\nplanet = \"Moon\"\n", "case").environment.gravity_m_s2 == 1.62);
}

TEST_CASE("the pore gas is read, written only when present, and refused out of range") {
  const auto air = vibcon::read_scenario_text("[environment]\nplanet = \"earth\"\ngas_viscosity_pa_s = 1.8e-5\n", "air.toml");
  CHECK(air.environment.gas_viscosity_pa_s == 1.8e-5);
  CHECK(vibcon::read_scenario_text(vibcon::scenario_to_toml(air), "roundtrip").environment.gas_viscosity_pa_s == 1.8e-5);
  CHECK(vibcon::scenario_to_json(air)["environment"]["gas_viscosity_pa_s"] == 1.8e-5);
  // Without gas the JSON (and so every hash and run key taken of it) is what it was before.
  CHECK_FALSE(vibcon::scenario_to_json(vibcon::paper_scenario())["environment"].contains("gas_viscosity_pa_s"));
  CHECK_THROWS_WITH(vibcon::read_scenario_text("[environment]\ngas_viscosity_pa_s = -1\n", "bad.toml"),
                    Catch::Contains("environment.gas_viscosity_pa_s"));
}
