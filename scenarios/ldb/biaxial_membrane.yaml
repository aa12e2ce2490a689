# Lac du Bonnet granite, biaxial compression with a flexible lateral boundary: the side walls are taken away
# and a chain of the outermost discs carries the confining pressure (controller `membrane`), so the specimen
# may bulge and shear as it would in a rubber jacket. The platens first hold σ3 too, then close.
name: ldb_biaxial_membrane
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
    modifiers:
      - {kind: voronoi_grains, grain_size: $grain_size}
      - {kind: bond_installer, gap: 0.01 mm, interaction_range: $interaction_range}
      - {kind: remove_walls, walls: [left, right]}
    stop: {steps: 1}
  - name: confine
    controllers:
      - {kind: membrane, stress: $confining}
      - {kind: servo_wall, walls: [bottom, top], stress: $confining}
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.01, max_steps: 100000}
  - name: load
    controllers:
      - {kind: membrane, stress: $confining}
      - {kind: platen, walls: [top, bottom], velocity: 0.05 m/s}
    stop: {peak_drop: 0.2, axial_strain: 0.03}
