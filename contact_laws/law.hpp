#pragma once
// What a contact law is. A law is pure physics: it gets the relative motion of the two bodies at the contact
// over one step (ContactKinematics) and its own per-contact state, and returns the contact force and moment
// in the contact frame (ContactForce). It never sees particle arrays, so the same law serves particle–particle
// and particle–wall contacts, and the contact loop around it is compiled once per law (no virtual call
// inside). The records and the frame are defined with the loop's interface in framework/contact_model.hpp;
// the equations of every law are in contact_laws/README.md.
//
// The two concepts below name every member a law must have. They are checked where a law is registered
// (contact_laws/register.cpp), so a missing member is one compile error that names it.
#include <concepts>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/config.hpp"
#include "framework/contact_model.hpp"
#include "framework/random.hpp"

namespace rockdem {

template <class L>
concept ContactLaw =
    // The state is saved and loaded as raw doubles, one column per name in state_fields().
    std::is_trivially_copyable_v<typename L::State> && std::is_default_constructible_v<typename L::State> &&
    sizeof(typename L::State) % sizeof(double) == 0 && std::is_copy_constructible_v<typename L::Params> &&
    requires(const typename L::Params& p, typename L::State& s, const typename L::State& cs,
             const ContactKinematics& k, const Params& block, double x) {
      // Identity and documentation: the name a scenario gives, one line for `rockdem list`, the parameter table.
      { L::name() } -> std::convertible_to<std::string>;
      { L::summary } -> std::convertible_to<const char*>;
      { L::table() } -> std::same_as<ParamTable>;
      // A validated parameter block (SI) and the out-of-plane thickness → the law's parameters.
      { L::parse(block, x) } -> std::same_as<typename L::Params>;
      { L::state_fields() } -> std::same_as<std::vector<std::string>>;
      // Whether contacts can break (then ContactForce::broke is read) and whether the law makes bonds.
      { L::breaks } -> std::convertible_to<bool>;
      { L::has_bonds } -> std::convertible_to<bool>;
      // The stored normal and shear forces, read by the stress sums and the contact probe.
      { cs.fn } -> std::convertible_to<double>;
      { cs.fs } -> std::convertible_to<double>;
      // The step itself.
      { L::force(k, s, p) } -> std::same_as<ContactForce>;
      // Whether a pair that no longer touches still interacts (a bond), and what is left when it separates.
      { L::acts_apart(cs) } -> std::convertible_to<bool>;
      { L::separate(s) };
      // Stiffnesses for the critical time step and for servo gains; the rotational one at mean radius x.
      { L::normal_stiffness(p, k) } -> std::convertible_to<double>;
      { L::max_normal_stiffness(p, x, x) } -> std::convertible_to<double>;
      { L::max_shear_stiffness(p, x, x) } -> std::convertible_to<double>;
      { L::max_rotational_stiffness(p, x) } -> std::convertible_to<double>;
      // Whether the discs' rotation must be integrated for these parameters.
      { L::needs_rotation(p) } -> std::convertible_to<bool>;
      { L::moment_of(cs) } -> std::convertible_to<double>;
      { L::status_of(cs) } -> std::convertible_to<int>;
      // The elastic energy stored at the contact, from the stored loads.
      { L::strain_energy(cs, k, p) } -> std::convertible_to<double>;
    };

// A law that bonds: the installer makes a bond stress-free at the current overlap x, with a strength factor
// drawn from the law's scatter (one draw per bond, from the run's seed).
template <class L>
concept BondLaw = ContactLaw<L> && L::has_bonds && L::breaks &&
                  requires(typename L::State& s, const typename L::Params& p, Random& rng, double x) {
                    { L::make_bond(s, x, x) };
                    { p.scatter.draw(rng) } -> std::convertible_to<double>;
                    // The physical bounds of contact_laws/README.md section 4 that this set breaks.
                    { L::admissibility(p) } -> std::same_as<std::vector<Violation>>;
                  };

}  // namespace rockdem
