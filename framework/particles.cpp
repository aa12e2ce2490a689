#include "framework/particles.hpp"

#include "framework/file_io.hpp"

namespace rockdem {

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<uint32_t>& order) {
  std::vector<T> out(order.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<uint32_t>& order) {
  apply(pos, order); apply(vel, order); apply(force, order);
  apply(angle, order); apply(omega, order); apply(torque, order);
  apply(radius, order); apply(mass, order); apply(inertia, order);
  apply(inv_mass, order); apply(inv_inertia, order);
  apply(material, order); apply(groups, order); apply(fixed, order); apply(clump, order); apply(grain, order);
}

std::string state_hash(const Particles& p) {
  const uint64_t h = fnv1a(p.pos.data(), p.pos.size() * sizeof(Vec2));
  return hex64(fnv1a(p.radius.data(), p.radius.size() * sizeof(double), h));
}

}  // namespace rockdem
