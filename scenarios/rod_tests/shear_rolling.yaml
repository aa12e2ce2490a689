# Combined shear and rolling at a held normal force with the elliptic interaction: the bond breaks when
# (F_s/R_s)² + (M/R_r)² reaches 1, before either load alone reaches its strength.
name: rod_shear_rolling
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, tensile_strength: 2 MPa, compressive_strength: 20 MPa,
              shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, interaction: elliptic}
contact_test:
  radius: 1 mm
  path:
    - {normal_force: 60.9 N}
    - {shear: 20 um, rotation: 0.02 rad, steps: 4000}
