# Shear at a held normal force, repeated at several normal forces: the break loads trace the shear strength
# envelope R_s(F_n) = R_s,max·e·χ·ln(1/χ), χ = (F_n + R_t)/(R_c + R_t), zero at −R_t = −20 N and at R_c = 200 N,
# peak R_s,max = 40 N at F_n = R_t·(… ) = (R_c + R_t)/e − R_t ≈ 60.9 N. After the break |F_s| = μ·F_n.
name: rod_shear_envelope
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, tensile_strength: 2 MPa, compressive_strength: 20 MPa,
              shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5}
contact_test:
  radius: 1 mm
  path:
    - {normal_force: 50 N}                  # reach the normal force, then hold it (servo)
    - {shear: 30 um, steps: 3000}           # 10 nm per step
  family:
    normal_force: [-15 N, -5 N, 10 N, 30 N, 60.9 N, 100 N, 150 N, 190 N]
