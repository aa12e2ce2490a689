#pragma once
#include <numbers>

#include "framework/particles.hpp"

namespace rockdem {

// How a disc's mass is counted. `disc`: a cylinder of the run's thickness (the 2D default). `sphere`: the
// mass and inertia of a sphere of that radius, which is what 3D-mass codes (LAMMPS atom_style sphere, PFC2D's
// default) use, so that scenes shared with them compare.
enum class MassModel { disc, sphere };

struct Material {
  double density = 2650;
  MassModel mass_model = MassModel::disc;
};

inline void assign_mass(Particles& p, size_t i, const Material& m, double thickness) {
  const double r = p.radius[i];
  if (m.mass_model == MassModel::disc) {
    p.mass[i] = m.density * std::numbers::pi * r * r * thickness;
    p.inertia[i] = 0.5 * p.mass[i] * r * r;
  } else {
    p.mass[i] = m.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    p.inertia[i] = 0.4 * p.mass[i] * r * r;
  }
  p.inv_mass[i] = 1.0 / p.mass[i];
  p.inv_inertia[i] = 1.0 / p.inertia[i];
}

inline void assign_masses(Particles& p, const Material& m, double thickness) {
  for (size_t i = 0; i < p.size(); ++i) assign_mass(p, i, m, thickness);
}

}  // namespace rockdem
