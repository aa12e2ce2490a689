# Compression of a bonded pair: F_n = kn·δ until F_n = R_c = σ_c·B·t = 200 N (δ = 20 µm, step 200); the
# crushed bond then acts as an unbonded contact (no tension, friction).
name: rod_compression
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, tensile_strength: 2 MPa, compressive_strength: 20 MPa,
              shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5}
contact_test:
  radius: 1 mm
  path:
    - {normal: -30 um, steps: 300}
    - {normal: 40 um, steps: 400}     # unload: no tension after the break
