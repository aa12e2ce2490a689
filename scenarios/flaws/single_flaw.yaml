# A single open flaw in the Lac du Bonnet specimen (31.7 × 63.4 mm, about 830 discs) under uniaxial
# compression: the flaw is cut out of the packed specimen before it is bonded, then the platens close as in
# ../ldb/uniaxial.yaml. report.md holds the peak, the first macro-crack (stress, type, where it started) and
# the cracks; cracks.svg numbers and classifies them, cracks_at_*.svg show them at the marked stresses.
#   rockdem run scenarios/flaws/single_flaw.yaml --set vars.angle=30deg
#   rockdem sweep scenarios/flaws/single_flaw_sweep.yaml --jobs 2   (0–90° in 15° steps, both laws, 5 seeds)
# The geometry is ours, chosen for the specimen's size, not Lee & Jeon's (2011): their dimensions were not
# available to us. The flaw is 2a = 12 mm long (about 0.38 of the width), its aperture 2 mm (1.3 mean disc
# diameters, so that a slot of discs is removed along it), and it sits at the centre.
name: single_flaw
law: jiang_bond
targets: ../ldb/lac_du_bonnet.yaml
seed: 1
vars:
  r_min: 0.6 mm
  r_max: 0.996 mm
  packing_seed: 7         # the specimen's packing (specimen.yaml), drawn apart from `seed`
  grain_size: 5 mm
  angle: 45 deg           # inclination of the flaw from the horizontal (the plane normal to σ1)
  flaw_length: 12 mm
  aperture: 2 mm
  peak_drop: 0.3          # the test ends once the load has fallen this share below its peak
specimen: {packer: load, scenario: ../ldb/specimen.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, every: 50}
phases:
  - name: bond
    modifiers:
      - {kind: flaw, name: flaw, length: $flaw_length, aperture: $aperture, angle: $angle}
      - {kind: voronoi_grains, grain_size: $grain_size}
      - {kind: bond_installer, gap: 0.01 mm}
      - {kind: remove_walls, walls: [left, right]}
    stop: {equilibrium: 1.0e-3, max_steps: 50000}
    zero_velocities: true
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.05 m/s}]
    stop: {peak_drop: $peak_drop, axial_strain: 0.02}
