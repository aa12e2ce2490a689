#pragma once
// A simulation is its scene plus the ordered stages run every step:
//   detect → forces → boundaries → integrate
// (recorders and stop conditions run around the step, at their own intervals; see phase.hpp).
#include <array>
#include <map>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/contact_model.hpp"
#include "framework/controller.hpp"
#include "framework/fire.hpp"
#include "framework/log.hpp"
#include "framework/neighbor.hpp"
#include "framework/scene.hpp"

namespace rockdem {

struct StageTime {
  const char* name;
  double seconds = 0;
};

class Simulation {
 public:
  Scene scene;
  std::unique_ptr<ContactModel> contacts;
  NeighborList neighbors;
  Logger log;
  uint64_t seed = 1;
  int threads = 1;  // results are bit-identical for any count

  // Neighbour skin; 0 means automatic (a quarter of the mean radius).
  double skin_setting = 0;
  // Time step: fixed when > 0, otherwise safety × critical estimate, evaluated at the start of every phase.
  double fixed_dt = 0;
  double dt_safety = 0.8;
  // Rotation is integrated only when the contact law produces torques (friction or moments).
  bool rotation = true;
  // Set for the phases that minimise with FIRE (framework/fire.hpp) instead of damped dynamics.
  std::optional<Fire> fire;

  // Finishes setting up after particles and walls exist: masses derived, neighbour list, contact sync.
  void prepare();
  // Called at every phase start: a fresh neighbour list (so that everything after depends only on the state)
  // and the time step.
  void begin_phase();
  // One step through the pipeline. Throws SimulationError on instability.
  void step(const std::vector<Controller*>& controllers);

  // The detect stage: rebuilds the candidate lists when a body may have closed the skin.
  void detect();
  // A rebuild now, with at least this skin (a bond installer that bonds across gaps wider than the skin).
  void rebuild_with_skin(double skin);
  // Every bond break of the run, stamped with the step it happened in.
  std::vector<BondEvent> events;
  // Values a phase script records into series.csv (columns declared by the scenario).
  std::map<std::string, double> user_values;
  double script_seconds = 0;  // wall time of phase scripts (and the measurements they asked for)
  // FNV-1a of the particle positions and radii as the packer left them: runs with the same hash started from
  // the identical specimen (what a comparison of laws relies on).
  std::string specimen_hash;
  void invalidate_neighbors() { force_rebuild_ = true; }
  double skin() const { return skin_; }
  double min_radius() const { return min_radius_; }
  std::array<StageTime, 4>& stage_times() { return stage_times_; }

 private:
  void rebuild();
  double skin_ = 0, min_radius_ = 0;
  double max_disp2_ = 0;
  bool force_rebuild_ = true;
  std::array<StageTime, 4> stage_times_{{{"detect"}, {"forces"}, {"boundaries"}, {"integrate"}}};
};

}  // namespace rockdem
