# Rolling at a held normal force, at several normal forces: the break moments trace R_r(F_n) = ρ_r·B·R_s(F_n)
# (peak 8e-3 N·m); after the break |M| ≤ ζ·F_n·B/6.
name: rod_rolling_envelope
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, tensile_strength: 2 MPa, compressive_strength: 20 MPa,
              shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path:
    - {normal_force: 50 N}
    - {rotation: 0.05 rad, steps: 5000}
  family:
    normal_force: [-15 N, 10 N, 60.9 N, 150 N, 190 N]
