# Lac du Bonnet granite, direct tension: the bonded specimen's walls are all taken away, the discs of the top
# and bottom 4 mm are gripped (groups grip_top, grip_bottom) and pulled apart at 0.01 m/s each until the
# tensile stress has fallen to half its peak. report.json gives tensile_strength.
name: ldb_tension
law: jiang_bond
targets: lac_du_bonnet.yaml
seed: 1
vars:
  r_min: 0.6 mm           # particle size of the specimen (radii uniform in [r_min, r_max])
  r_max: 0.996 mm
  packing_seed: 7         # the specimen's packing (specimen.yaml), drawn apart from `seed`
  grain_size: 5 mm        # Voronoi grains: only a law file with a group_contact_law on grain_* uses them
  interaction_range: 1    # bond_installer: also bond pairs within this multiple of r_i + r_j (1: off)
specimen: {packer: load, scenario: specimen.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: pull, test: direct_tension, every: 20}
phases:
  - name: bond
    modifiers:
      - {kind: voronoi_grains, grain_size: $grain_size}
      - {kind: bond_installer, gap: 0.01 mm, interaction_range: $interaction_range}
      - {kind: remove_walls, walls: [left, right, bottom, top]}
      - {kind: group, name: grip_bottom, x_min: -1 m, x_max: 1 m, y_min: -1 m, y_max: 4 mm}
      - {kind: group, name: grip_top, x_min: -1 m, x_max: 1 m, y_min: 59.4 mm, y_max: 1 m}
    stop: {equilibrium: 1.0e-3, max_steps: 50000}
    zero_velocities: true
  - name: pull
    controllers: [{kind: grip, top: grip_top, bottom: grip_bottom, velocity: 0.01 m/s}]
    stop: {peak_drop: 0.5, axial_strain: -0.01}
