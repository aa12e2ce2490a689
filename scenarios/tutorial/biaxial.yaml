# The tutorial's test (scenarios/tutorial/README.md): biaxial compression of laws/my_rock.yaml at `vars.confining`,
# on the Lac du Bonnet specimen built with coarser discs (about 470), with frames for ParaView. Copy this folder to
# start your own rock: the law file, this test, and scenarios/ldb/ for the other tests.
name: tutorial_biaxial
law: my_rock                    # laws/my_rock.yaml beside this file
seed: 1                         # the bonds' strength scatter and which pairs stay unbonded
vars:
  r_min: 0.8 mm                 # radii uniform in [r_min, r_max]
  r_max: 1.33 mm
  packing_seed: 7         # the specimen's packing (specimen.yaml), drawn apart from `seed`
  confining: 5 MPa
specimen: {packer: load, scenario: ../ldb/specimen.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, every: 50}
  - {kind: xdmf, every: 2000}   # discs, bonds and walls for ParaView: xdmf/discs.xdmf
phases:
  - name: bond
    modifiers: [{kind: bond_installer, gap: 0.01 mm}]
    stop: {steps: 1}
  - name: confine
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: $confining}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.01, max_steps: 100000}
  - name: load
    controllers:
      - {kind: servo_wall, walls: [left, right], stress: $confining, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.05 m/s}
    stop: {peak_drop: 0.2, axial_strain: 0.03}
