# Parallel bond, tension and bending together: σ̄ = −F̄n/Ā + |M̄|·R̄/Ī grows 2.5e4 Pa per step from each, and
# reaches σ̄c = 10 MPa at step 200: F̄n = −100 N, M̄ = 0.0333 N·m at the break.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa}
contact_test:
  radius: 1 mm
  path: [{normal: 1 um, rotation: 1e-3 rad, steps: 400}]
expect:
  tol_rel: 0.006
  runs:
    - {break_mode: tension, break_step: 201, break_normal_force: -100, break_moment: 0.0333333}
