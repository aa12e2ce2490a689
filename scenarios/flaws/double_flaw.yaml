# Two open flaws in the Lac du Bonnet specimen under uniaxial compression, in the layout of Lee & Jeon (2011):
# a horizontal flaw above, an inclined flaw underneath. Their dimensions and spacing were not available to us,
# so the geometry is ours and every length is a var: both flaws 10 mm long with a 2 mm aperture, the upper one
# centred 6 mm above and 3 mm left of the specimen's centre, the lower one 6 mm below and 3 mm right, so that
# they overlap by 4 mm horizontally when the lower one is horizontal too. The log prints the ligament between
# the inner tips, the bridging angle, the overlap and the spacing; report.md adds the coalescence (stress,
# category) and the crack maps.
#   rockdem run scenarios/flaws/double_flaw.yaml --set vars.angle=60deg
#   rockdem sweep scenarios/flaws/double_flaw_sweep.yaml --jobs 2     (0–90° in 15° steps, both laws, 5 seeds)
name: double_flaw
law: jiang_bond
targets: ../ldb/lac_du_bonnet.yaml
seed: 1
vars:
  r_min: 0.6 mm
  r_max: 0.996 mm
  packing_seed: 7         # the specimen's packing (specimen.yaml), drawn apart from `seed`
  grain_size: 5 mm
  angle: 45 deg           # inclination of the lower flaw from the horizontal
  flaw_length: 10 mm
  aperture: 2 mm
  peak_drop: 0.3          # the test ends once the load has fallen this share below its peak
  upper_x: -3 mm
  upper_y: 6 mm
  lower_x: 3 mm
  lower_y: -6 mm
specimen: {packer: load, scenario: ../ldb/specimen.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, every: 50}
phases:
  - name: bond
    modifiers:
      - {kind: flaw, name: upper, length: $flaw_length, aperture: $aperture, angle: 0 deg, offset_x: $upper_x, offset_y: $upper_y}
      - {kind: flaw, name: lower, length: $flaw_length, aperture: $aperture, angle: $angle, offset_x: $lower_x, offset_y: $lower_y}
      - {kind: voronoi_grains, grain_size: $grain_size}
      - {kind: bond_installer, gap: 0.01 mm}
      - {kind: remove_walls, walls: [left, right]}
    stop: {equilibrium: 1.0e-3, max_steps: 50000}
    zero_velocities: true
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.05 m/s}]
    stop: {peak_drop: $peak_drop, axial_strain: 0.02}
