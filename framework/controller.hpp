#pragma once
// Boundary controllers set wall velocities each step from what the walls measure (servo) or a prescription
// (platen). They run between the forces and the integration stages.
#include <string>
#include <vector>

#include "framework/scene.hpp"

namespace rockdem {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void begin(Scene& scene) = 0;  // at the start of the phase
  // When a phase continues from a checkpoint: take up the state the walls were saved with.
  virtual void resume(Scene& scene) { begin(scene); }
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
};

}  // namespace rockdem
