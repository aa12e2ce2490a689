#include "framework/registry.hpp"

namespace rockdem {

void register_platen(Catalog& c);
void register_servo_wall(Catalog& c);

void register_controllers(Catalog& c) {
  register_platen(c);
  register_servo_wall(c);
}

}  // namespace rockdem
