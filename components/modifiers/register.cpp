#include "framework/modifier.hpp"
#include "framework/registry.hpp"

namespace rockdem {

void register_bond_installer(Catalog& c);
void register_group(Catalog& c);
void register_remove_walls(Catalog& c);
void register_carve(Catalog& c);
void register_floaters(Catalog& c);
void register_voronoi_grains(Catalog& c);
void register_flaw(Catalog& c);
void register_jaws(Catalog& c);
void register_platens(Catalog& c);
void register_clumps(Catalog& c);

void register_modifiers(Catalog& c) {
  register_bond_installer(c);
  register_group(c);
  register_remove_walls(c);
  register_carve(c);
  register_floaters(c);
  register_voronoi_grains(c);
  register_flaw(c);
  register_jaws(c);
  register_platens(c);
  register_clumps(c);
}

}  // namespace rockdem
