# Biaxial test on a granular specimen: about 4,000 polydisperse discs are packed by radius expansion,
# consolidated isotropically by four servo walls, then sheared between two platens to 10 % axial strain while
# the side walls hold the confining stress. Runs in well under a minute on this
# project's 2-core reference machine.
name: biaxial_granular
seed: 42
thickness: 1 m

material:
  density: 2650 kg/m^3

contact_law:
  name: linear
  modulus: 500 MPa          # kn = thickness · modulus
  stiffness_ratio: 2.5      # ks = kn / 2.5
  friction: 0.5

packing_contact_law:
  friction: 0.1             # low friction while packing gives a dense specimen, which dilates when sheared

integration:
  safety: 0.8               # time step = 0.8 · min √(m / Σk), evaluated at each phase start
  local_damping: 0.7        # Cundall local damping, the quasi-static default

specimen:
  packer: radius_expansion
  width: 58 mm
  height: 116 mm
  r_min: 0.5 mm
  r_max: 0.83 mm            # r_max / r_min = 1.66
  porosity: 0.16            # ≈ 4,000 discs
  stress: 0.1 MPa           # settled at a low isotropic stress

recorders:
  - kind: series
    every: 500

phases:
  - name: consolidate
    controllers:
      - {kind: servo_wall, walls: [left, right, bottom, top], stress: 1 MPa}
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.005, max_steps: 200000}
    save_specimen: specimen.h5

  - name: shear
    controllers:
      # A servo wall lags a specimen that dilates under it; a gain near 1 keeps the lag under 1 %.
      - {kind: servo_wall, walls: [left, right], stress: 1 MPa, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.05 m/s}
    stop: {axial_strain: 0.10}
