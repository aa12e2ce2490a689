# Lac du Bonnet granite, uniaxial compression: the project's main job. The specimen (about 830 discs,
# 31.7 × 63.4 mm) is built once by specimen.yaml and reused; here it is bonded with the law `law` names
# (laws/jiang_bond.yaml; try --set law=parallel_bond), its side walls are taken away, and the platens close
# at 0.05 m/s each until the stress has fallen 30 % below the peak. report.md holds E, ν, UCS, σ_cc, σ_ci,
# σ_cd, the five stages and the bond breaks; report.svg and crack_map.svg are the pictures.
name: ldb_uniaxial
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
  - {kind: report, phase: load, every: 50}
phases:
  - name: bond
    modifiers:
      - {kind: voronoi_grains, grain_size: $grain_size}
      - {kind: bond_installer, gap: 0.01 mm, interaction_range: $interaction_range}     # pairs closer than 0.01 mm (1/60 of the smallest radius) are bonded
      - {kind: remove_walls, walls: [left, right]}
    stop: {equilibrium: 1.0e-3, max_steps: 50000}
    zero_velocities: true
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.05 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.02}
