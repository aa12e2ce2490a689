// Faults a hostile user or machine supplies: a full disk (simulated by ROCKDEM_FAULT_WRITE_BYTES, which makes
// the write that passes a byte budget fail with ENOSPC), run folders that cannot be made, a folder another
// run holds, and identical runs that must give identical bytes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "framework/file_io.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {
const std::string root = std::string(ROCKDEM_TESTS_DIR) + "/..";
const std::string small = root + "/scenarios/biaxial_granular.yaml --set specimen.width=20mm --set specimen.height=40mm "
                                 "--set phases.1.stop.axial_strain=0.01 --quiet";

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}
}  // namespace

TEST_CASE("faults: on a full disk the run exits 1 saying so, and every file named as complete is whole", "[faults]") {
  const std::string ref = test::temp_dir("full_disk_ref");
  REQUIRE(test::run_cli("run " + small + " --out " + ref).status == 0);
  uint64_t total = 0;
  for (const auto& f : files_in(ref)) total += std::filesystem::file_size(ref + "/" + f);
  // Budgets that end the disk inside config.resolved.yaml, series.csv, specimen.h5, series.svg and run.h5.
  int failed = 0;
  for (uint64_t budget : {uint64_t(100), uint64_t(3000), uint64_t(60000), total / 2, total - 5000}) {
    const std::string out = test::temp_dir("full_disk_" + std::to_string(budget));
    auto r = test::run_cli("run " + small + " --out " + out, "ROCKDEM_FAULT_WRITE_BYTES=" + std::to_string(budget));
    INFO("budget " << budget << ": " << r.output);
    CHECK(r.status == 1);
    CHECK_THAT(r.output, Catch::Contains("disk full (No space left on device)"));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    failed += r.status == 1;
    for (const auto& f : files_in(out)) {
      INFO(f);
      if (f == "log.txt" || f == ".lock" || f.ends_with(".part")) continue;
      // Deterministic runs: a file under its final name is whole exactly when it equals the full run's.
      CHECK(test::read_text(out + "/" + f) == test::read_text(ref + "/" + f));
    }
    CHECK_THAT(test::read_text(out + "/log.txt"), !Catch::Contains("done:"));
  }
  CHECK(failed == 5);
}

TEST_CASE("faults: a run folder that cannot be made is bad input naming the folder and the cause", "[faults]") {
  const std::string dir = test::temp_dir("not_a_folder");
  std::filesystem::create_directories(dir);
  test::write_text(dir + "/file", "x");
  auto below_file = test::run_cli("run " + small + " --out " + dir + "/file/run");
  CHECK(below_file.status == 2);
  CHECK_THAT(below_file.output, Catch::Contains(dir + "/file/run: cannot create the run folder: a part of the path is a file"));
  auto in_proc = test::run_cli("run " + small + " --out /proc/rockdem_run");
  CHECK(in_proc.status == 2);
  CHECK_THAT(in_proc.output, Catch::Contains("/proc/rockdem_run: cannot create the run folder"));
  if (geteuid() != 0) {  // root writes into a read-only folder regardless of its mode
    std::filesystem::create_directories(dir + "/ro");
    std::filesystem::permissions(dir + "/ro", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    auto ro = test::run_cli("run " + small + " --out " + dir + "/ro/run");
    CHECK(ro.status == 2);
    CHECK_THAT(ro.output, Catch::Contains("permission denied"));
  }
  auto dir_as_scenario = test::run_cli("run " + dir + " --out " + dir + "/x");
  CHECK(dir_as_scenario.status == 2);
  std::filesystem::create_directories(dir + "/folder.yaml");
  for (const char* cmd : {"run ", "check "}) {
    auto r = test::run_cli(cmd + dir + "/folder.yaml");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("folder.yaml: cannot open scenario file: not a regular file"));
  }
}

TEST_CASE("faults: a second run on a locked run folder is refused with exit 2, naming the holder", "[faults]") {
  const std::string dir = test::temp_dir("locked");
  std::filesystem::create_directories(dir);
  {
    FolderLock held(dir);
    auto second = test::run_cli("run " + small + " --out " + dir);
    INFO(second.output);
    CHECK(second.status == 2);
    CHECK_THAT(second.output, Catch::Contains("in use by another rockdem run (pid " + std::to_string(getpid()) + ")"));
    CHECK_FALSE(std::filesystem::exists(dir + "/series.csv"));
    CHECK_FALSE(std::filesystem::exists(dir + "/series.csv.part"));
    auto resume = test::run_cli("resume " + dir);
    CHECK(resume.status == 2);
  }
  // Released with its holder: the folder is usable again.
  CHECK(test::run_cli("run " + small + " --out " + dir).status == 0);
}

TEST_CASE("faults: identical runs give byte-identical files, HDF5 included (cmp)", "[faults][determinism]") {
  const std::string a = test::temp_dir("same_a"), b = test::temp_dir("same_b");
  REQUIRE(test::run_cli("run " + small + " --out " + a).status == 0);
  // HDF5 object timestamps have a resolution of a second: the runs must be in different seconds.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  REQUIRE(test::run_cli("run " + small + " --out " + b).status == 0);
  int compared = 0;
  for (const auto& f : files_in(a)) {
    if (f == "log.txt" || f == ".lock") continue;  // wall times, and the pid of the holder
    INFO(f);
    CHECK(test::run_cli("cmp " + a + "/" + f + " " + b + "/" + f, "", false).status == 0);
    ++compared;
  }
  CHECK(files_in(a).count("run.h5") == 1);
  CHECK(files_in(a).count("specimen.h5") == 1);
  CHECK(compared >= 5);
}

TEST_CASE("faults: a specimen-cache entry is whole or absent when the disk fills while it is built", "[faults]") {
  const std::string dir = test::temp_dir("cache_full");
  const std::string run = "run " + root + "/scenarios/ldb/uniaxial.yaml --set vars.r_min=1.2mm --set vars.r_max=2mm --quiet "
                          "--specimen-cache " + dir + "/specimens";
  auto failed = test::run_cli(run + " --out " + dir + "/first", "ROCKDEM_FAULT_WRITE_BYTES=30000");
  INFO(failed.output);
  CHECK(failed.status == 1);
  CHECK_THAT(failed.output, Catch::Contains("specimen.h5: could not write the state: cannot close the file: disk full"));
  CHECK(files_in(dir + "/specimens").empty());  // not even the builder's private folder
  CHECK_FALSE(std::filesystem::exists(dir + "/first/series.csv"));
  // The next run builds the entry afresh, whole.
  auto again = test::run_cli(run + " --out " + dir + "/second");
  CHECK(again.status == 0);
  const auto entries = files_in(dir + "/specimens");
  REQUIRE(entries.size() == 1);
  CHECK_THAT(test::read_text(dir + "/specimens/" + *entries.begin() + "/log.txt"), Catch::Contains("done:"));
  CHECK(read_group_names(dir + "/specimens/" + *entries.begin() + "/specimen.h5").empty());
}
