// The xdmf recorder across a checkpoint: a killed run, resumed, leaves the frames and indexes of the run that
// was never stopped, byte for byte; a series whose frames were taken away is refused, not continued. (What the
// files hold, read by meshio, is tests/python/test_xdmf.py.)
#include <catch2/catch.hpp>

#include <map>

#include "support.hpp"

using namespace rockdem;

namespace {

const std::string scenario = std::string(ROCKDEM_TESTS_DIR) + "/python/xdmf_uniaxial.yaml";
// Slower loading than the Python test's, so that the run is still going when it is killed.
const std::string slower = " --set checkpoint.every=500 --set phases.1.controllers.0.velocity=0.02";

std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out[e.path().filename().string()] = test::read_text(e.path().string());
  return out;
}

}  // namespace

TEST_CASE("xdmf: a killed run, resumed, writes the frames and indexes of the uninterrupted run", "[e2e][restart]") {
  const std::string full = test::temp_dir("xdmf_full"), killed = test::temp_dir("xdmf_killed");
  auto r = test::run_cli("run " + scenario + slower + " --quiet --out " + full);
  INFO(r.output);
  REQUIRE(r.status == 0);
  auto k = test::kill_in_phase("run " + scenario + slower, killed, 1);
  INFO(k.output);
  REQUIRE(k.status == 0);
  REQUIRE(std::filesystem::exists(killed + "/xdmf/discs.xdmf"));  // the killed run's index is whole

  // A copy without its frames cannot continue the series.
  const std::string stripped = test::temp_dir("xdmf_stripped");
  std::filesystem::copy(killed, stripped, std::filesystem::copy_options::recursive);
  for (const auto& e : std::filesystem::directory_iterator(stripped + "/xdmf"))
    if (e.path().extension() == ".h5") std::filesystem::remove(e.path());
  auto refused = test::run_cli("resume " + stripped + " --quiet");
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, Catch::Contains("xdmf frames but only 0 are left"));

  auto resumed = test::run_cli("resume " + killed + " --quiet");
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  const auto a = files_of(full + "/xdmf"), b = files_of(killed + "/xdmf");
  CHECK(a.size() > 10);
  REQUIRE(a.size() == b.size());
  for (const auto& [name, bytes] : a) {
    INFO(name);
    REQUIRE(b.count(name));
    CHECK(b.at(name) == bytes);
  }
}
