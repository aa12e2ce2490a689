# Scene B of the shared benchmark with jiang_bond: the granular_10k packing, the pairs
# with gap < 0.001 bonded, no side walls, the bottom platen fixed and the top one moving down at 0.5 until
# bonds break. Units are those of the packing file (LAMMPS lj).
name: bonded_10k_jiang_bond
seed: 1
material: {density: 1, mass_model: sphere}
contact_law:
  name: jiang_bond
  kn: 1.0e5
  ks: 28571.428571428572
  tensile_strength: 500       # R_t = σ_t·B·t with B ≈ r̄ ≈ 1.3
  compressive_strength: 5000
  shear_strength: 1000
  rolling_factor: 0.2
  friction: 0.5
integration: {timestep: 5.0e-4, local_damping: 0}
neighbor: {skin: 0.4}
specimen:
  packer: from_file
  file: granular_10k/packing.txt
  columns: [id, x, y, r, class]
  walls: platens
  y_min: 0
  y_max: 260.072227
recorders:
  - {kind: series, every: 1000}
phases:
  - name: load
    modifiers:
      - {kind: bond_installer, gap: 0.001}   # the 19,079 pairs of granular_10k/bonds.txt
    controllers:
      - {kind: platen, walls: top, velocity: 0.5}
    stop: {steps: 10000}
