# Lac du Bonnet granite, Brazilian test: the disc (D ≈ 32 mm, built once by specimen_disc.yaml) is bonded
# and squeezed between two platens at 0.05 m/s each until the load has fallen 30 % below its peak;
# report.json gives σ_t = 2P/(πDt).
name: ldb_brazilian
law: jiang_bond
targets: lac_du_bonnet.yaml
seed: 1
vars:
  r_min: 0.6 mm           # particle size of the specimen (radii uniform in [r_min, r_max])
  r_max: 0.996 mm
  packing_seed: 7         # the specimen's packing (specimen_disc.yaml), drawn apart from `seed`
  grain_size: 5 mm        # Voronoi grains: only a law file with a group_contact_law on grain_* uses them
  interaction_range: 1    # bond_installer: also bond pairs within this multiple of r_i + r_j (1: off)
specimen: {packer: load, scenario: specimen_disc.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, test: brazilian, every: 20}
phases:
  - name: bond
    modifiers: [{kind: voronoi_grains, grain_size: $grain_size}, {kind: bond_installer, gap: 0.01 mm, interaction_range: $interaction_range}]
    stop: {steps: 1}
  # The platens close on the poles under a seating stress small against the strength (the disc was cut from
  # a box held slightly wider than it).
  - name: seat
    controllers: [{kind: servo_wall, walls: [top, bottom], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.02, max_steps: 100000}
    zero_velocities: true
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.05 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.05}
