# Direct tension of a bonded pair (jiang_bond): F_n = −kn·u until F_n = −R_t = −σ_t·B·t, then nothing.
# Here B = λ·r̄ = 1 mm, t = 10 mm, R_t = 2 MPa · 1e-5 m² = 20 N, reached at u = R_t/kn = 2 µm (step 200).
name: rod_tension
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: &law
  name: jiang_bond
  kn: 1.0e7               # N/m
  ks: 4.0e6
  width_factor: 1.0
  tensile_strength: 2 MPa
  compressive_strength: 20 MPa
  shear_strength: 4 MPa   # R_s,max = 40 N at χ = 1/e
  rolling_factor: 0.2     # R_r,max = 0.2 · B · R_s,max = 8e-3 N·m
  friction: 0.5
  rolling_residual: 1.0
contact_test:
  radius: 1 mm
  path:
    - {normal: 4 um, steps: 400}
