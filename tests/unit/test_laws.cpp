// One generic, table-driven test for every contact law: each file under tests/laws/ is a two-particle
// contact test (the same format `rockdem contact` runs) plus an `expect:` block of closed-form results —
// break mode, step and loads, and loads at given steps. Adding a law means adding files, not test code.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "framework/cli/contact_test.hpp"
#include "framework/registry.hpp"
#include "framework/scenario.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

// |actual − expected| ≤ tol_abs + tol_rel·|expected|
void check_value(const std::string& what, double actual, const YAML::Node& spec, double tol_rel, double tol_abs) {
  double expected = spec.as<double>();
  INFO(what << ": got " << actual << ", expected " << expected);
  CHECK(std::abs(actual - expected) <= tol_abs + tol_rel * std::abs(expected));
}

double sample_value(const ContactSample& s, const std::string& key) {
  if (key == "normal_force") return s.fn;
  if (key == "shear_force") return s.fs;
  if (key == "moment") return s.m;
  if (key == "status") return s.status;
  if (key == "normal_displacement") return s.un;
  if (key == "shear_displacement") return s.us;
  if (key == "rotation") return s.theta;
  throw std::runtime_error("unknown sample quantity " + key);
}

void check_sample(const std::string& where, const ContactSample& s, const YAML::Node& spec, double tol_rel, double tol_abs) {
  for (const auto& kv : spec) {
    const std::string key = kv.first.as<std::string>();
    if (key == "step" || key == "tol_rel" || key == "tol_abs") continue;
    check_value(where + " " + key, sample_value(s, key), kv.second, spec["tol_rel"] ? spec["tol_rel"].as<double>() : tol_rel,
                spec["tol_abs"] ? spec["tol_abs"].as<double>() : tol_abs);
  }
}

}  // namespace

TEST_CASE("laws: every case under tests/laws reproduces its closed form", "[laws]") {
  const std::string dir = std::string(ROCKDEM_TESTS_DIR) + "/laws";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 10);
  for (const std::string& file : files) {
    SECTION(std::filesystem::path(file).filename().string()) {
      YAML::Node doc = YAML::LoadFile(file);
      YAML::Node expect = YAML::Clone(doc["expect"]);
      doc.remove("expect");
      REQUIRE(expect.IsMap());
      ContactTest ct = ContactTest::build(ConfigTree::from_yaml(doc, file));
      std::vector<ContactRun> runs = ct.run();
      const double tol_rel = expect["tol_rel"] ? expect["tol_rel"].as<double>() : 0.01;
      const double tol_abs = expect["tol_abs"] ? expect["tol_abs"].as<double>() : 1e-9;
      YAML::Node per_run = expect["runs"];
      REQUIRE(per_run.size() == runs.size());
      for (size_t r = 0; r < runs.size(); ++r) {
        const ContactRun& run = runs[r];
        const YAML::Node e = per_run[r];
        const std::string where = file + " run " + run.label;
        if (e["break_mode"]) {
          INFO(where);
          REQUIRE(run.broke);
          CHECK(std::string(break_mode_name(run.event.mode)) == e["break_mode"].as<std::string>());
          if (e["break_step"]) {
            INFO(where << ": break at step " << run.event.step);
            CHECK(std::abs(double(run.event.step) - e["break_step"].as<double>()) <= 2);  // ±2: loads lag one step
          }
          if (e["break_normal_force"]) check_value(where + " break normal force", run.event.fn, e["break_normal_force"], tol_rel, tol_abs);
          if (e["break_shear_force"]) check_value(where + " break shear force", run.event.fs, e["break_shear_force"], tol_rel, tol_abs);
          if (e["break_moment"]) check_value(where + " break moment", run.event.moment, e["break_moment"], tol_rel, tol_abs);
        } else if (e["no_break"]) {
          INFO(where);
          CHECK_FALSE(run.broke);
        }
        for (const auto& spec : e["samples"]) {
          const uint64_t step = spec["step"].as<uint64_t>();
          auto it = std::find_if(run.samples.begin(), run.samples.end(), [&](const ContactSample& s) { return s.step == step; });
          INFO(where << " step " << step);
          REQUIRE(it != run.samples.end());
          check_sample(where + " step " + std::to_string(step), *it, spec, tol_rel, tol_abs);
        }
        if (e["last"]) check_sample(where + " last sample", run.samples.back(), e["last"], tol_rel, tol_abs);
      }
    }
  }
}

namespace {

// The final state of a run, as bytes: particles (kinematics and loads) and every contact's law state.
struct FinalState {
  std::vector<double> particles;
  std::vector<uint32_t> pairs;
  std::vector<double> contacts;
  size_t events = 0;
  bool operator==(const FinalState&) const = default;
};

FinalState final_state(Simulation& sim) {
  FinalState f;
  const Particles& p = sim.scene.particles;
  for (size_t i = 0; i < p.size(); ++i)
    f.particles.insert(f.particles.end(), {p.pos[i].x(), p.pos[i].y(), p.vel[i].x(), p.vel[i].y(), p.angle[i], p.omega[i],
                                           p.force[i].x(), p.force[i].y(), p.torque[i]});
  for (bool walls : {false, true}) {
    const ContactStateBlock b = sim.contacts->save(walls);
    f.pairs.insert(f.pairs.end(), b.first.begin(), b.first.end());
    f.pairs.insert(f.pairs.end(), b.second.begin(), b.second.end());
    f.contacts.insert(f.contacts.end(), b.values.begin(), b.values.end());
  }
  f.events = sim.events.size();
  return f;
}

// A bonded lattice (when the law bonds) of about 1,200 discs of the case's radius, squeezed by a platen in
// two phases; the first saves its state. More than 1,024 contacts, so two threads split the contact loop.
YAML::Node harness_scenario(const YAML::Node& law_case, bool bonds, const std::string& phases) {
  YAML::Node s;
  s["name"] = "law_harness";
  for (const char* key : {"thickness", "material", "contact_law"})
    if (law_case[key]) s[key] = YAML::Clone(law_case[key]);
  YAML::Node spec = YAML::Load("{packer: hex_lattice, columns: 30, rows: 40}");
  spec["radius"] = law_case["contact_test"]["radius"] ? law_case["contact_test"]["radius"] : YAML::Node("1 mm");
  s["specimen"] = spec;
  s["recorders"] = YAML::Load("[{kind: series, every: 100}]");
  s["phases"] = YAML::Load(phases);
  if (bonds) s["phases"][0]["modifiers"] = YAML::Load("[{kind: bond_installer, gap: 1.0e-9}]");
  return s;
}

}  // namespace

TEST_CASE("laws: every law of tests/laws gives the same state on 1, 2 and 3 threads, in a team smaller than asked, and through save and load", "[laws]") {
  const std::string dir = std::string(ROCKDEM_TESTS_DIR) + "/laws";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  // The platen moves 2 % of the lattice height over 1,200 steps at the automatic time step, so that strong
  // enough loads reach the contacts (and, for most cases, break bonds) whatever the case's stiffness.
  for (const std::string& file : files) {
    SECTION(std::filesystem::path(file).filename().string()) {
      const YAML::Node doc = YAML::LoadFile(file);
      const std::string law = doc["contact_law"]["name"].as<std::string>();
      const auto* entry = Catalog::get().contact_laws.find(law);
      REQUIRE(entry != nullptr);
      const std::string platen = "controllers: [{kind: platen, walls: [top], strain_rate: 8.0}]";
      const std::string first = "{name: first, " + platen + ", stop: {steps: 600}, save_specimen: mid.h5}";
      const std::string second = "{name: second, " + platen + ", stop: {steps: 600}}";
      auto run = [&](const YAML::Node& scenario, int threads, const std::string& out) {
        Scenario sc = Scenario::build(ConfigTree::from_yaml(YAML::Clone(scenario), file));
        RunOptions opt;
        opt.out_dir = out;
        opt.quiet = true;
        opt.threads = threads;
        sc.run(opt);
        return final_state(sc.simulation());
      };
      const YAML::Node both = harness_scenario(doc, entry->info.has_bonds, "[" + first + ", " + second + "]");
      const std::string out1 = test::temp_dir("harness_1_" + law), out2 = test::temp_dir("harness_2_" + law);
      const FinalState one = run(both, 1, out1);
      const FinalState two = run(both, 2, out2);
      // Three threads: slots then come from two chunks, for two owners.
      const FinalState three = run(both, 3, test::temp_dir("harness_3_" + law));
      // Two threads asked for inside a parallel region, where the team is one thread: the pass's other path.
      FinalState one_of_two;
      int outer_team = 0;
      const int levels = omp_get_max_active_levels();
      omp_set_max_active_levels(1);
#pragma omp parallel num_threads(2)
      {
#pragma omp master
        {
          outer_team = omp_get_num_threads();  // two, or the inner region would not be held to one thread
          one_of_two = run(both, 2, test::temp_dir("harness_team_" + law));
        }
      }
      omp_set_max_active_levels(levels);
      REQUIRE(outer_team == 2);
      INFO(file << ": " << one.pairs.size() / 2 << " contacts, " << one.events << " bond breaks");
      REQUIRE(one.pairs.size() / 2 > 1024);
      CHECK(one == two);
      CHECK(one == three);
      CHECK(one == one_of_two);
      // Saved after the first phase, loaded by another scenario, continued: the same as running on.
      YAML::Node resumed = harness_scenario(doc, false, "[" + second + "]");
      resumed["specimen"] = YAML::Load("{packer: load, reset_clock: false}");
      resumed["specimen"]["file"] = out1 + "/mid.h5";
      const FinalState again = run(resumed, 1, test::temp_dir("harness_loaded_" + law));
      CHECK(again == one);
    }
  }
}
