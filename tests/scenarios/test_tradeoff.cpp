// `rockdem tradeoff`: the table of cost against error, on a small bonded uniaxial test.
#include <catch2/catch.hpp>
#include <filesystem>

#include "framework/json.hpp"
#include "support.hpp"

using namespace rockdem;

TEST_CASE("tradeoff: a variant equal to the reference has zero error, a faster platen costs fewer steps and some accuracy", "[tradeoff][cli]") {
  const std::string out = test::temp_dir("tradeoff_small");
  auto r = test::run_cli("tradeoff " + std::string(ROCKDEM_TESTS_DIR) + "/tradeoff/small.yaml --quiet --jobs 2 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* f : {"tradeoff.md", "tradeoff.json", "tradeoff.csv", "tradeoff.svg"}) CHECK(std::filesystem::is_regular_file(out + "/" + f));
  const Json j = read_json(out + "/tradeoff.json");
  const Json& rows = j["variants"];
  REQUIRE(rows.size() == 3);
  const Json &ref = rows[0], &same = rows[1], &fast = rows[2];
  CHECK(ref["setting"] == "reference");
  // The same settings run again: the same numbers to the last bit, so the error is exactly zero.
  CHECK(same["max_error"].get<double>() == 0.0);
  CHECK(same["steps"].get<double>() == ref["steps"].get<double>());
  for (const auto& [figure, e] : same["errors"].items()) CHECK(e["mean"].get<double>() == 0.0);
  // Four times the platen speed: fewer steps, and the figures move.
  CHECK(fast["steps"].get<double>() < 0.9 * ref["steps"].get<double>());
  CHECK(fast["max_error"].get<double>() > 0.01);
  // The scenario as shipped runs at the default safety factor, 0.8, which is the reference's: the same runs.
  const Json& shipped = j["as_shipped"];
  CHECK(shipped["steps"].get<double>() == ref["steps"].get<double>());
  CHECK(shipped["max_error"].get<double>() == 0.0);
  CHECK_THAT(test::read_text(out + "/tradeoff.md"), Catch::Contains("As shipped: ") && Catch::Contains("largest error 0.00 % (within the tolerance)"));
  // The reference's own value is never recommended as a saving.
  CHECK_THAT(test::read_text(out + "/tradeoff.md"), !Catch::Contains("Recommended for 50.00 %: `integration.safety=0.8`"));
}
