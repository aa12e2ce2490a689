# Parallel bond, pure bending (θ2 = −θ1 = θ/2, equal radii): M = k̄n·Ī·θ, Ī = (2/3)R̄³t; breaks at
# θ_f = σ̄c/(k̄n·R̄) = 1e-3 rad with M_f = (2/3)·σ̄c·R̄²·t = 0.06667 N·m, in tension (the bending stress).
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa}
contact_test:
  radius: 1 mm
  path: [{rotation: 2e-3 rad, steps: 400}]
expect:
  tol_abs: 3.5e-4
  runs:
    - {break_mode: tension, break_step: 201, break_moment: 0.0666667}
