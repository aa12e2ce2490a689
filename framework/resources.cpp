#include "framework/resources.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace rockdem {

double available_bytes() {
  double have = 0;
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("MemAvailable:")) have = std::stod(line.substr(13)) * 1024;  // "MemAvailable: N kB"
  if (have <= 0) have = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) have = std::min(have, double(lim.rlim_cur));
  return have;
}

namespace {

std::string gigabytes(double bytes) {
  if (!(bytes < 1e300)) return "an unbounded amount";
  std::ostringstream os;
  os.precision(3);
  os << bytes / 1e9 << " GB";
  return os.str();
}

}  // namespace

double memory_estimate(const Packer& packer) { return packer.particle_estimate() * bytes_per_particle + packer.scratch_bytes(); }

void check_memory(const Packer& packer, const ConfigNode& at) {
  const double n = packer.particle_estimate();
  const double need = memory_estimate(packer);
  const double have = available_bytes();
  if (!(need <= have) || !(n < 4.0e9)) {
    std::ostringstream os;
    os.precision(3);
    os << "the specimen needs about " << gigabytes(need) << " of memory (" << n << " discs), more than the "
       << gigabytes(have) << " available, expected a smaller box, larger discs or a smaller count";
    at.fail(os.str());
  }
}

}  // namespace rockdem
