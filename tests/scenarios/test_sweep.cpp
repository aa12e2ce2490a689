// `rockdem sweep`: a scenario over a table of values and seeds, each point in its own folder, resumable.
#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>

#include "framework/json.hpp"
#include "support.hpp"

using namespace rockdem;
namespace fs = std::filesystem;

namespace {
const std::string dir = std::string(ROCKDEM_TESTS_DIR) + "/sweep/";
}

TEST_CASE("sweep: every point at every seed, one table; run again, only the points not whole run", "[sweep][cli]") {
  const std::string out = test::temp_dir("sweep_small");
  auto r = test::run_cli("sweep " + dir + "small.yaml --jobs 2 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("4 points, 0 whole already, 4 to run"));
  for (const char* f : {"sweep.md", "sweep.csv", "sweep.json", "sweep.svg"}) CHECK(fs::is_regular_file(out + "/" + f));
  const Json j = read_json(out + "/sweep.json");
  REQUIRE(j["points"].size() == 2);
  // A stronger bond, a stronger specimen: the sweep really varied the key.
  const double weak = j["points"][0]["ucs"]["mean"].get<double>(), strong = j["points"][1]["ucs"]["mean"].get<double>();
  CHECK(j["points"][0]["contact_law.tensile_strength"] == "8 MPa");
  CHECK(strong > 1.2 * weak);
  CHECK(j["points"][0]["ucs"]["n"] == 2);
  const std::string table = test::read_text(out + "/sweep.csv");

  // The same sweep again: nothing to run, the same table.
  auto again = test::run_cli("sweep " + dir + "small.yaml --out " + out);
  CHECK(again.status == 0);
  CHECK_THAT(again.output, Catch::Contains("4 whole already, 0 to run"));
  CHECK(test::read_text(out + "/sweep.csv") == table);

  // A point killed before it finished (no point.json) and one that failed: exactly those two run again, and
  // the table comes out the same (same scenario and seed, same bytes).
  fs::remove(out + "/points/p001-seed2/point.json");
  test::write_text(out + "/points/p002-seed1/point.json", "{\"exit_code\": 1, \"sets\": []}");
  auto resumed = test::run_cli("sweep " + dir + "small.yaml --out " + out);
  INFO(resumed.output);
  CHECK(resumed.status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("2 whole already, 2 to run"));
  CHECK(test::read_text(out + "/sweep.csv") == table);
}

TEST_CASE("sweep: a point that fails is reported with its log, the others still tabled; exit status 1", "[sweep][cli]") {
  const std::string out = test::temp_dir("sweep_fail");
  // Every point's loading phase may run at most 50 steps: all four stop as failures ("more than max_steps").
  auto r = test::run_cli("sweep " + dir + "small.yaml --out " + out +
                         " --set 'phases.1.stop={peak_drop: 0.3, axial_strain: 0.02, max_steps: 50}'");
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("4 of 4 runs failed"));
  const std::string md = test::read_text(out + "/sweep.md");
  CHECK_THAT(md, Catch::Contains("Failed points"));
  CHECK_THAT(md, Catch::Contains("/points/p001-seed1/log.txt"));
}

TEST_CASE("sweep: ranges, zip, and bad sweep files refused with file, line and key", "[sweep][cli][config]") {
  auto ok = test::run_cli("check " + dir + "range_zip.yaml");
  INFO(ok.output);
  CHECK(ok.status == 0);
  const std::string folder = test::temp_dir("sweep_bad");
  fs::create_directories(folder);
  const std::string bad = folder + "/bad.yaml";
  auto refused = [&](const std::string& body, const std::string& expect) {
    test::write_text(bad, "sweep: bad\nscenario: " + dir + "../tradeoff/small_uniaxial.yaml\n" + body);
    auto r = test::run_cli("check " + bad);
    INFO(body << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::StartsWith(bad + ":"));
    CHECK_THAT(r.output, Catch::Contains(expect));
  };
  refused("axes: [{key: contact_law.friction, from: 0.2, to: 0.6, step: 0.2 deg}]\n", "the same unit");
  refused("axes: [{key: contact_law.friction, values: [\"0.2\"], from: \"0\"}]\n", "either values or from");
  refused("axes: [{key: contact_law.friction, values: [\"0.2\", \"0.3\"]}, {key: law, values: [a]}]\ncombine: zip\n", "as many values");
  refused("axes: [{key: contact_law.friction, values: [\"0.2\"]}]\nplot: {x: law, y: [ucs]}\n", "not an axis");
  refused("axes: [{key: contact_law.frictoin, values: [\"0.2\"]}]\n", "frictoin");
}

TEST_CASE("sweep: the Slurm engine on a single-node cluster gives the local engine's table; a failed task is reported and re-submitted",
          "[sweep][slurm]") {
  // The cluster: munged, slurmctld and slurmd of Debian's packages on loopback, started for this test alone.
  const std::string root = test::temp_dir("sweep_slurm");
  fs::create_directories(root);
  const std::string local = root + "/local", slurm = root + "/slurm", fail = root + "/fail";
  auto l = test::run_cli("sweep " + dir + "small.yaml --jobs 2 --quiet --out " + local);
  REQUIRE(l.status == 0);
  const std::string bin = ROCKDEM_BINARY;
  const std::string script = root + "/on_cluster.sh";
  test::write_text(script, "set -u\n" + bin + " sweep " + dir + "small.yaml --engine slurm --out " + slurm + " > " + root +
                               "/slurm.txt 2>&1; echo $? > " + root + "/slurm.status\n" + bin + " sweep " + dir +
                               "one_fails.yaml --engine slurm --out " + fail + " > " + root + "/fail1.txt 2>&1; echo $? > " + root +
                               "/fail1.status\n" + bin + " sweep " + dir + "one_fails.yaml --engine slurm --out " + fail + " > " + root +
                               "/fail2.txt 2>&1; echo $? > " + root + "/fail2.status\n");
  // A task cancelled while it runs leaves no exit file: its state comes from scontrol.
  const std::string cancel = root + "/cancel";
  test::write_text(script, test::read_text(script) + bin + " sweep " + dir + "cancelled.yaml --engine slurm --out " + cancel +
                               " > " + root + "/cancel.txt 2>&1 & pid=$!\nfor i in $(seq 600); do [ -f " + cancel +
                               "/slurm/job_id ] && break; sleep 0.1; done\nsleep 2\nscancel $(cat " + cancel +
                               "/slurm/job_id)\nwait $pid; echo $? > " + root + "/cancel.status\n");
  auto c = test::run_cli(std::string(ROCKDEM_TESTS_DIR) + "/slurm/with_cluster.sh bash " + script, "", false);
  INFO(c.output);
  REQUIRE(c.status == 0);
  INFO(test::read_text(root + "/slurm.txt"));
  CHECK(test::read_text(root + "/slurm.status") == "0\n");
  CHECK_THAT(test::read_text(root + "/slurm.txt"), Catch::Contains("slurm: job array"));
  // Same scenario, same seeds, same bytes: the table does not depend on where the points ran.
  CHECK(test::read_text(slurm + "/sweep.csv") == test::read_text(local + "/sweep.csv"));
  CHECK(test::read_text(slurm + "/sweep.json") == test::read_text(local + "/sweep.json"));
  // The failed task: exit status 1, its error and log in sweep.md; the second run submits only it again.
  INFO(test::read_text(root + "/fail1.txt"));
  CHECK(test::read_text(root + "/fail1.status") == "1\n");
  CHECK_THAT(test::read_text(root + "/fail1.txt"), Catch::Contains("1 of 2 runs failed"));
  CHECK_THAT(test::read_text(fail + "/sweep.md"), Catch::Contains("p002-seed1: ") && Catch::Contains("max_steps") &&
                                                      Catch::Contains("/points/p002-seed1/log.txt"));
  CHECK_THAT(test::read_text(root + "/fail2.txt"), Catch::Contains("1 whole already, 1 to run"));
  INFO(test::read_text(root + "/cancel.txt"));
  CHECK(test::read_text(root + "/cancel.status") == "1\n");
  CHECK_THAT(test::read_text(cancel + "/sweep.md"), Catch::Contains("ended without its exit file: Slurm state CANCELLED"));
}

TEST_CASE("sweep: a sweep killed halfway resumes with only the points it had not finished", "[sweep][cli]") {
  const std::string out = test::temp_dir("sweep_killed");
  // One point at a time; SIGKILL (no chance to tidy up) once the first point is whole.
  const std::string cmd = std::string(ROCKDEM_BINARY) + " sweep " + dir + "small.yaml --jobs 1 --quiet --out " + out +
                          " & pid=$!; for i in $(seq 600); do [ -f " + out + "/points/p001-seed1/point.json ] && break; sleep 0.05; done; "
                          "kill -9 $pid; wait $pid; exit 0";
  auto killed = test::run_cli("bash -c '" + cmd + "'", "", false);
  INFO(killed.output);
  REQUIRE(fs::is_regular_file(out + "/points/p001-seed1/point.json"));
  CHECK(!fs::is_regular_file(out + "/sweep.csv"));  // the table is written only at the end
  auto resumed = test::run_cli("sweep " + dir + "small.yaml --jobs 2 --out " + out);
  INFO(resumed.output);
  CHECK(resumed.status == 0);
  // The first point is kept; the ones the kill cut short or never started run now.
  CHECK(std::regex_search(resumed.output, std::regex("4 points, [1-3] whole already, [1-3] to run")));
  const Json j = read_json(out + "/sweep.json");
  CHECK(j["points"][0]["ucs"]["n"] == 2);
  CHECK(j["points"][1]["ucs"]["n"] == 2);
}

TEST_CASE("sweep: --threads and --specimen-cache are taken, and two threads a run give one thread's table", "[sweep][cli]") {
  const std::string root = test::temp_dir("sweep_threads");
  auto one = test::run_cli("sweep " + dir + "small.yaml --jobs 2 --quiet --out " + root + "/one");
  auto two = test::run_cli("sweep " + dir + "small.yaml --jobs 2 --quiet --threads 2 --specimen-cache " + root + "/cache --out " + root + "/two");
  INFO(one.output << two.output);
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  // The figures, not the wall times: sweep.csv has no timing column. (The small sweep's lattice is built in place,
  // so its runs put nothing in the cache.)
  CHECK(test::read_text(root + "/one/sweep.csv") == test::read_text(root + "/two/sweep.csv"));
  CHECK(test::read_text(root + "/one/points/p002-seed2/events.csv") == test::read_text(root + "/two/points/p002-seed2/events.csv"));
}
