#include "framework/controller.hpp"
#include "framework/registry.hpp"

namespace rockdem {

void register_platen(Catalog& c);
void register_servo_wall(Catalog& c);
void register_grip(Catalog& c);
void register_membrane(Catalog& c);
void register_clamp(Catalog& c);
void register_applied_load(Catalog& c);

void register_controllers(Catalog& c) {
  register_platen(c);
  register_servo_wall(c);
  register_grip(c);
  register_membrane(c);
  register_clamp(c);
  register_applied_load(c);
}

}  // namespace rockdem
