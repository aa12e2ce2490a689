#pragma once
// Boundary controllers set wall velocities each step from what the walls measure (servo) or a prescription
// (platen). They run between the forces and the integration stages.
#include <optional>
#include <string>
#include <vector>

#include "framework/scene.hpp"

namespace rockdem {
struct Measures;
}

namespace rockdem {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void begin(Scene& scene) = 0;  // at the start of the phase
  // When a phase continues from a checkpoint: take up the state the walls were saved with, and what state()
  // returned when the checkpoint was written (a grip's reference length, say).
  virtual void resume(Scene& scene, const std::vector<double>& saved) { (void)saved, begin(scene); }
  virtual std::vector<double> state() const { return {}; }
  virtual void apply(Scene& scene) = 0;  // every step
  virtual void end(Scene& scene) = 0;    // at the end of the phase (walls stop)
  // Largest relative deviation from a stress target, for stop conditions; 0 for controllers without one.
  virtual double relative_error(const Scene&) const { return 0; }
  virtual bool has_target() const { return false; }
  virtual std::string describe() const = 0;
  virtual std::vector<std::string> wall_names() const { return {}; }
  // A script's change of a setting ("velocity" of a platen, "stress" of a servo). Returns false when this
  // controller has no such setting; throws std::invalid_argument for a value out of range.
  virtual bool set(const std::string& what, double value) { (void)what, (void)value; return false; }
  virtual std::string kind() const = 0;
  // The axial strain rate it imposes (1/s, magnitude) once begun, for a kinematic controller (platen, grip):
  // what a phase that must strain the specimen to end can count on. None for one that follows a target.
  virtual std::optional<double> axial_strain_rate(const Scene&) const { return std::nullopt; }
  // Boundaries that are not walls (grips, a membrane) know what they impose and carry: they write it into
  // the measurements (stress, strain, the load whose peak the stop rule watches) after the walls are measured.
  virtual void annotate(const Scene&, Measures&) const {}
  // A line for the log once the phase has ended (a clamp's reaction), or "".
  virtual std::string end_note() const { return ""; }
};

}  // namespace rockdem
