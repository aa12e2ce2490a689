#include "framework/packer.hpp"
#include "framework/registry.hpp"

namespace rockdem {

void register_radius_expansion(Catalog& c);
void register_circle_expansion(Catalog& c);
void register_from_file(Catalog& c);
void register_hex_lattice(Catalog& c);
void register_load(Catalog& c);
void register_multi_layer_undercompaction(Catalog& c);
void register_gravity_deposition(Catalog& c);

void register_packers(Catalog& c) {
  register_radius_expansion(c);
  register_circle_expansion(c);
  register_from_file(c);
  register_hex_lattice(c);
  register_load(c);
  register_multi_layer_undercompaction(c);
  register_gravity_deposition(c);
}

}  // namespace rockdem
