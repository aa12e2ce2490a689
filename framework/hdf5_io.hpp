#pragma once
// The state of a run in HDF5: particles, walls, contacts with their law state, clock. The same layout is
// run.h5 (the final state) and specimen.h5 (a state another scenario starts from). Values are stored as the
// doubles they are in memory, so a load reproduces the state bit for bit.
#include <map>
#include <string>
#include <vector>

#include "framework/simulation.hpp"

namespace rockdem {

// Writes under a temporary name and renames when complete. `progress` (a checkpoint's place in the run) is
// stored as attributes of a group "progress".
// `arrays` (longer lists: a phase's interior reference) are datasets progress/NAME.
using ProgressArrays = std::map<std::string, std::vector<double>>;
void save_state(const std::string& path, const Simulation& sim, const std::map<std::string, double>& progress = {},
                const ProgressArrays& arrays = {});
std::map<std::string, double> read_progress(const std::string& path);
ProgressArrays read_progress_arrays(const std::string& path);

// Loads particles, walls, clock and (when the law matches the simulation's) the contact state. Throws
// ConfigError naming the file for a missing or malformed file.
void load_state(const std::string& path, Simulation& sim, std::string& note);

// The names of the walls in a state file (a cheap check of the file before a run).
std::vector<std::string> read_wall_names(const std::string& path);
std::vector<std::string> read_group_names(const std::string& path);

}  // namespace rockdem
