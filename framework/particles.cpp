#include "framework/particles.hpp"

#include <cstdio>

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
  apply(material, order); apply(groups, order); apply(fixed, order);
}

std::string state_hash(const Particles& p) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  mix(p.pos.data(), p.pos.size() * sizeof(Vec2));
  mix(p.radius.data(), p.radius.size() * sizeof(double));
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

}  // namespace rockdem
