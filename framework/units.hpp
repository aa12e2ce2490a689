#pragma once
#include <string>
#include <string_view>

namespace rockdem::units {

// Physical dimension as exponents of mass, length, time and plane angle. Angle is kept separate from
// "dimensionless" so that `friction: 30 deg` is refused while `friction_angle: 30 deg` is accepted.
struct Dim {
  int mass = 0, length = 0, time = 0, angle = 0;
  constexpr bool operator==(const Dim&) const = default;
  constexpr Dim operator*(const Dim& o) const {
    return {mass + o.mass, length + o.length, time + o.time, angle + o.angle};
  }
  constexpr Dim pow(int e) const { return {mass * e, length * e, time * e, angle * e}; }
};

inline constexpr Dim none{};
inline constexpr Dim angle{0, 0, 0, 1};
inline constexpr Dim length{0, 1, 0, 0};
inline constexpr Dim mass{1, 0, 0, 0};
inline constexpr Dim time{0, 0, 1, 0};
inline constexpr Dim rate{0, 0, -1, 0};                 // 1/s
inline constexpr Dim velocity{0, 1, -1, 0};             // m/s
inline constexpr Dim force{1, 1, -2, 0};                // N
inline constexpr Dim stress{1, -1, -2, 0};              // Pa
inline constexpr Dim density{1, -3, 0, 0};              // kg/m^3
inline constexpr Dim stiffness{1, 0, -2, 0};            // N/m
inline constexpr Dim energy{1, 2, -2, 0};               // J
inline constexpr Dim angular_velocity{0, 0, -1, 1};     // rad/s
inline constexpr Dim moment{1, 2, -2, 0};               // N*m (the dimension of energy, named for what it is)

// SI name of a dimension, for messages and parameter tables ("Pa", "N/m", "m/s", "-").
std::string si_name(const Dim& d);

struct Quantity {
  double value = 0;  // SI
  Dim dim;
};

// Parses "200 MPa", "0.27 mm", "1e-3 /s", "2630 kg/m^3", "30 deg" or a plain number (taken as SI, dimension
// unknown to the caller). Throws std::invalid_argument with a short reason on malformed text or unknown units.
// `has_unit` tells whether a unit was written.
Quantity parse(std::string_view text, bool& has_unit);

}  // namespace rockdem::units
