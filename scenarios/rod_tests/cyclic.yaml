# Cyclic shear at a held normal force with growing amplitude: elastic loops while bonded, then the residual
# friction loop |F_s| = μ·F_n once the bond has broken.
name: rod_cyclic_shear
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, tensile_strength: 2 MPa, compressive_strength: 20 MPa,
              shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5}
contact_test:
  radius: 1 mm
  path:
    - {normal_force: 60.9 N}
    - {shear: 5 um, steps: 500}
    - {shear: -10 um, steps: 1000}
    - {shear: 10 um, steps: 1000}
    - {shear: -20 um, steps: 2000}
    - {shear: 20 um, steps: 2000}
    - {shear: -20 um, steps: 2000}
