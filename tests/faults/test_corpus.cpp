// The malformed corpus: variants of every shipped YAML scenario, each broken in one way a hostile or careless
// user would (cut short, a value of the wrong kind, a unit of the wrong dimension, a key twice or misspelt, a
// line lost, a tab, an unbalanced bracket), generated here rather than stored. `rockdem check` must answer
// each with exit 2 and one line that names a file, or exit 0 for a variant that is still a valid scenario;
// never a signal, another status, or more than 60 s. ROCKDEM_CORPUS_STRIDE=N checks every Nth variant only:
// the sanitizer run (.ci/sanitize) takes every second one, where each check costs five times as much, and the
// plain build checks them all.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <regex>

#include "support.hpp"

using namespace rockdem;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string replace_first(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  return at == std::string::npos ? std::string() : s.replace(at, from.size(), to);
}

// Every variant of one scenario's text (empty strings are mutations that found nothing to break).
std::vector<std::string> variants(const std::string& text) {
  std::vector<std::string> out;
  out.push_back(text.substr(0, text.size() / 3));
  out.push_back(text.substr(0, 2 * text.size() / 3));
  const std::vector<std::string> lines = lines_of(text);
  // key: scalar value lines, each given a value of another kind (rotating through the bad values).
  const std::regex scalar_line(R"(^(\s*-?\s*[a-z_]+): ([^\[{#][^#]*?)\s*(#.*)?$)");
  const char* bad_values[] = {"-1e400", "abc", "[1, 2]", "{}", "-5", "1e300 mm", "", "$nope"};
  int changed = 0;
  for (size_t k = 0; k < lines.size() && changed < 8; ++k) {
    std::smatch m;
    if (!std::regex_match(lines[k], m, scalar_line) || m[1].str().find("name") != std::string::npos) continue;
    std::vector<std::string> v = lines;
    v[k] = m[1].str() + ": " + bad_values[changed % 8];
    out.push_back(joined(v));
    ++changed;
  }
  for (size_t k = 0; k < lines.size(); ++k)  // the first top-level key, twice
    if (!lines[k].empty() && std::isalpha(static_cast<unsigned char>(lines[k][0]))) {
      std::vector<std::string> v = lines;
      v.insert(v.begin() + long(k) + 1, lines[k]);
      out.push_back(joined(v));
      std::vector<std::string> misspelt = lines;
      misspelt[k] = "x" + lines[k];
      out.push_back(joined(misspelt));
      break;
    }
  for (const char* key : {"phases:", "specimen:", "contact_law:"}) {
    std::vector<std::string> v;
    for (const auto& l : lines)
      if (!l.starts_with(key)) v.push_back(l);
    out.push_back(v.size() < lines.size() ? joined(v) : std::string());
  }
  out.push_back(replace_first(text, "\n  ", "\n\t "));
  out.push_back(replace_first(text, "{", "{{"));
  out.push_back(replace_first(text, "]", ""));
  out.push_back(replace_first(text, " MPa", " m/s"));
  out.push_back(replace_first(text, " mm", " kg"));
  out.push_back(replace_first(text, "kind: ", "kind: no_such_"));
  out.push_back(replace_first(text, "walls: [", "walls: [nowhere, "));
  return out;
}

}  // namespace

TEST_CASE("corpus: malformed variants of the shipped scenarios are refused with exit 2 naming a file", "[faults][corpus]") {
  const std::string scenarios = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios";
  const std::string dir = test::temp_dir("corpus");
  std::filesystem::create_directories(dir);
  const char* stride_text = std::getenv("ROCKDEM_CORPUS_STRIDE");
  const size_t stride = stride_text ? std::max(1, std::atoi(stride_text)) : 1;
  size_t seen = 0;
  int total = 0, refused = 0, accepted = 0;
  double slowest = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(scenarios)) {
    const std::string path = e.path().string();
    if (e.path().extension() != ".yaml" || path.find("/laws/") != std::string::npos ||
        e.path().filename() == "lac_du_bonnet.yaml")
      continue;
    const std::string text = test::read_text(path);
    // Suites and contact tests have their own front ends; this corpus is of scenarios.
    if (text.find("\nsuite:") != std::string::npos || text.find("\ncontact_test:") != std::string::npos) continue;
    const std::vector<std::string> vs = variants(text);
    for (size_t k = 0; k < vs.size(); ++k) {
      if (vs[k].empty() || seen++ % stride != 0) continue;
      // Beside the copies, the scenario's own folder still resolves its relative files (laws, specimens).
      const std::string file = dir + "/" + e.path().stem().string() + "__" + std::to_string(k) + ".yaml";
      test::write_text(file, vs[k] + "\nscenario_folder: " + e.path().parent_path().string() + "\n");
      const auto t0 = std::chrono::steady_clock::now();
      auto r = test::run_cli("check " + file + " --lua-instructions 10000000", "timeout -s KILL 60");
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      slowest = std::max(slowest, seconds);
      ++total;
      INFO(file << " (variant " << k << " of " << path << "): status " << r.status << "\n" << r.output);
      CHECK((r.status == 0 || r.status == 2));
      CHECK(seconds < 60);
      if (r.status == 2) {
        ++refused;
        CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
        CHECK_THAT(r.output, Catch::Matches(R"(^[^ :]+\.(yaml|lua|h5)(:[0-9]+:[0-9]+)?: .*\n$)"));
      } else {
        ++accepted;
      }
    }
  }
  std::cout << "corpus: " << total << " variants (every " << stride << "), " << refused << " refused with exit 2, " << accepted
            << " still valid (exit 0), slowest check " << slowest << " s\n";
  CHECK(refused * int(stride) >= 150);
}
