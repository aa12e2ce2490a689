# Lac du Bonnet granite, Brazilian test with the ISRM's curved jaws on the disc packed against its circle
# (specimen_disc_circle.yaml, D = 30.2 mm): brazilian_jaws.yaml on that disc. Its rim discs all touch the
# circle, so a jaw of 1.5 × the disc's radius, just touching its pole, bears on the rim discs near the pole
# rather than on the one disc a carved rim sticks out with. The circle's halves become the jaws; seated and
# loaded as there; report.json gives σ_t = 2P/(πDt), the contacts on a jaw and the arc they load, at the peak.
name: ldb_brazilian_circle_jaws
law: jiang_bond
targets: lac_du_bonnet.yaml
seed: 1
vars:
  r_min: 0.6 mm           # particle size of the specimen (radii uniform in [r_min, r_max])
  r_max: 0.996 mm
  packing_seed: 7         # the specimen's packing (specimen_disc_circle.yaml), drawn apart from `seed`
  grain_size: 5 mm        # Voronoi grains: only a law file with a group_contact_law on grain_* uses them
  interaction_range: 1    # bond_installer: also bond pairs within this multiple of r_i + r_j (1: off)
  radius_ratio: 1.5       # the jaw's radius over the disc's (ISRM)
specimen: {packer: load, scenario: specimen_disc_circle.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, test: brazilian, every: 20}
phases:
  - name: bond
    modifiers:
      - {kind: jaws, walls: [top, bottom], radius_ratio: $radius_ratio}
      - {kind: voronoi_grains, grain_size: $grain_size}
      - {kind: bond_installer, gap: 0.01 mm, interaction_range: $interaction_range}
    stop: {steps: 1}
  # The jaws close on the poles under a seating stress small against the strength.
  - name: seat
    controllers: [{kind: servo_wall, walls: [top, bottom], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.02, max_steps: 100000}
    zero_velocities: true
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.05 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.05}
