// Every test process keeps the specimens it builds in a cache of its own, never in the user's
// (~/.cache/rockdem): tests stay independent of each other and of the machine. The rockdem processes a test
// starts inherit it. A cache given from outside (ROCKDEM_SPECIMEN_CACHE) is used as it is.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  std::string own;
  if (const char* given = std::getenv("ROCKDEM_SPECIMEN_CACHE"); !given || !*given) {
    own = (std::filesystem::temp_directory_path() / ("rockdem_test_" + std::to_string(getpid()) + "_specimens")).string();
    setenv("ROCKDEM_SPECIMEN_CACHE", own.c_str(), 1);
  }
  const int status = Catch::Session().run(argc, argv);
  std::error_code ec;
  if (!own.empty()) std::filesystem::remove_all(own, ec);
  return status;
}
