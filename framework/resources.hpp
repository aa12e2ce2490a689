#pragma once
// Resource limits checked before anything is allocated: a scenario that needs more memory than the machine
// has is bad input, refused with the estimate, rather than a failed allocation halfway through a run.
#include "framework/config.hpp"
#include "framework/packer.hpp"

namespace rockdem {

// What this process may allocate: the memory the kernel reports available, or less under a ulimit -v.
double available_bytes();

// The memory a specimen built by `packer` needs, from its estimate of the discs (0 when it cannot tell before
// it runs, as for a loaded specimen).
double memory_estimate(const Packer& packer);

// Fails at `at` (the specimen block) when the packer's estimate exceeds available_bytes().
void check_memory(const Packer& packer, const ConfigNode& at);

}  // namespace rockdem
