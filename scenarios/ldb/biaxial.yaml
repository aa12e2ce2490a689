# Lac du Bonnet granite, biaxial compression with rigid servo side walls. The bonded specimen is first brought
# to the confining stress by all four walls, then the platens close while the side walls hold σ3
# (vars.confining; the suite runs several). Rigid side walls keep the sides straight and so constrain a shear
# band: biaxial_membrane.yaml is the same test with a flexible boundary.
name: ldb_biaxial
law: jiang_bond
targets: lac_du_bonnet.yaml
seed: 1
vars:
  r_min: 0.6 mm           # particle size of the specimen (radii uniform in [r_min, r_max])
  r_max: 0.996 mm
  packing_seed: 7         # the specimen's packing (specimen.yaml), drawn apart from `seed`
  grain_size: 5 mm        # Voronoi grains: only a law file with a group_contact_law on grain_* uses them
  interaction_range: 1    # bond_installer: also bond pairs within this multiple of r_i + r_j (1: off)
  confining: 10 MPa
specimen: {packer: load, scenario: specimen.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, every: 50}
phases:
  - name: bond
    modifiers: [{kind: voronoi_grains, grain_size: $grain_size}, {kind: bond_installer, gap: 0.01 mm, interaction_range: $interaction_range}]
    stop: {steps: 1}
  - name: confine
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: $confining}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.01, max_steps: 100000}
  - name: load
    controllers:
      - {kind: servo_wall, walls: [left, right], stress: $confining, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.05 m/s}
    stop: {peak_drop: 0.2, axial_strain: 0.03}
