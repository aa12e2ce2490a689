#include "framework/particles.hpp"

namespace rockdem {

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<uint32_t>& order) {
  std::vector<T> out(v.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<uint32_t>& order) {
  apply(pos, order); apply(vel, order); apply(force, order);
  apply(angle, order); apply(omega, order); apply(torque, order);
  apply(radius, order); apply(mass, order); apply(inertia, order);
  apply(inv_mass, order); apply(inv_inertia, order);
  apply(material, order); apply(groups, order); apply(fixed, order);
}

}  // namespace rockdem
