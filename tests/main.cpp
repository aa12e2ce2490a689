// Every test process keeps the specimens it builds in a cache of its own, never in the user's
// (~/.cache/rockdem): tests stay independent of each other and of the machine. The rockdem processes a test
// starts inherit it. A cache given from outside (ROCKDEM_SPECIMEN_CACHE) is used as it is.
// The process's folders (support.hpp's temp_dir) are all named rockdem_test_<pid>_...: removed when every case
// passed, kept for a look when one failed. Its own specimen cache goes in every case.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string own;
  if (const char* given = std::getenv("ROCKDEM_SPECIMEN_CACHE"); !given || !*given) {
    own = (std::filesystem::temp_directory_path() / ("rockdem_test_" + std::to_string(getpid()) + "_specimens")).string();
    setenv("ROCKDEM_SPECIMEN_CACHE", own.c_str(), 1);
  }
  const int status = Catch::Session().run(argc, argv);
  std::error_code ec;
  if (!own.empty()) std::filesystem::remove_all(own, ec);
  const std::string prefix = "rockdem_test_" + std::to_string(getpid()) + "_";
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  if (!ec) {
    std::vector<std::filesystem::path> mine;
    for (const auto& entry : std::filesystem::directory_iterator(tmp, ec))
      if (entry.path().filename().string().rfind(prefix, 0) == 0) mine.push_back(entry.path());
    if (status == 0)
      for (const auto& dir : mine) std::filesystem::remove_all(dir, ec);
    else if (!mine.empty())
      std::fprintf(stderr, "test folders kept: %s*\n", (tmp / prefix).string().c_str());
  }
  return status;
}
