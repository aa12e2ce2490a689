# The Lac du Bonnet box packed by multi-layer undercompaction (Jiang, Konrad & Leroueil 2003) instead of radius
# expansion, for comparing the homogeneity of the packers (scenarios/ldb/README.md, Specimen genesis): five layers, the first
# undercompacted by 10 %, a nonlinear schedule (exponent 2), the target porosity the radius-expansion
# specimen ends at, then the 0.1 MPa installation stress. `--set specimen.layers=1` is the single-layer
# compaction of the same box. Its specimen.json is the comparison; load it like specimen.yaml to test it.
name: ldb_specimen_ucm
seed: 7
material: {density: 2630 kg/m^3}
vars:
  r_min: 0.6 mm
  r_max: 0.996 mm
  bond_gap: 0.01 mm
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen:
  packer: multi_layer_undercompaction
  width: 31.7 mm
  height: 63.4 mm
  r_min: $r_min
  r_max: $r_max
  porosity: 0.19
  layers: 5
  undercompaction: 0.1
  exponent: 2
  stress: 0.1 MPa
recorders:
  - {kind: specimen_report, gap: $bond_gap}
phases:
  - name: rest
    stop: {steps: 1}
    save_specimen: specimen.h5
