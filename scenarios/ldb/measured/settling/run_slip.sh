#!/usr/bin/env bash
# The friction state of the packing that `install` waits on (3,308 discs, seed 7, two threads; about 1.5 minutes):
# the share of contacts at the Coulomb limit through an installation from the FIRE-packed state at 1 MPa (its own
# path: the phase restarts its servo at every save); the
# installation as shipped, and from the same state with every contact's shear force zeroed; and the whole chain of
# scenarios/ldb/specimen.yaml with the shipped friction (FIRE) and with the packer's contacts frictionless (damped, then FIRE). Every run is
# deterministic: the steps are the figures.
#   scenarios/ldb/measured/settling/run_slip.sh
# Writes slip.csv (slip_fraction.py's rows, one per saved state) and slip_runs.csv (each run's phases: steps, at its
# stop or not; the specimen's porosity, coordination and locked-in stresses) beside this script; work folders
# under ${TMPDIR:-/tmp}/rockdem_slip.
set -euo pipefail
shopt -s inherit_errexit
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../../../..
rockdem=${ROCKDEM:-$root/build/rockdem}
py=/usr/bin/python3
work=${TMPDIR:-/tmp}/rockdem_slip
rm -rf "$work"
mkdir -p "$work"
specimen=$root/scenarios/ldb/specimen.yaml
size=(--set vars.r_min=0.3mm --set vars.r_max=0.498mm)
servo='[{kind: servo_wall, walls: [left, right, bottom, top], stress: $installation_stress}]'
install="{name: install, controllers: $servo, stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 200000}, zero_velocities: true, save_specimen: end.h5}"
run() {  # folder, then rockdem settings
  local dir=$work/$1
  shift
  "$rockdem" run "$specimen" --threads 2 --quiet --out "$dir" "${size[@]}" "$@" > /dev/null
}
runs=$here/slip_runs.csv
echo "run,phase,steps,stop,unbalanced_ratio,porosity,coordination,locked_sxx,locked_syy" > "$runs"
# stop: equilibrium (the phase's equilibrium stop), steps (a step count it was given) or max_steps. The floaters
# modifier settles the packing after each of its rounds, in steps of its own that the phase does not count: its
# row (phase floaters_modifier) gives them, and whether every round ended at rest.
rows() {  # run name, folder: one row per phase of its log, with its specimen.json if it wrote one
  $py - "$1" "$work/$2" >> "$runs" <<'PY'
import json, os, re, sys
name, d = sys.argv[1:]
spec = json.load(open(d + "/specimen.json")) if os.path.exists(d + "/specimen.json") else None
end = [f"{spec['porosity']:.4f}", f"{spec['coordination']:.3f}", f"{spec['locked_in_stress']['sxx']:.0f}",
       f"{spec['locked_in_stress']['syy']:.0f}"] if spec else ["", "", "", ""]
for line in open(d + "/log.txt"):
    m = re.match(r"phase (\w+): ended after (\d+) steps \((\w+).*unbalanced ratio ([0-9.e+-]+)", line)
    if m:
        print(",".join([name, m[1], m[2], m[3], m[4]] + end))
    m = re.match(r"floaters: .* after (\d+) rounds of (\d+) steps( \((\d+) of them ended at `cycles`)?", line)
    if m:
        print(",".join([name, "floaters_modifier", m[2], "equilibrium" if not m[3] else f"cycles in {m[4]} of {m[1]} rounds", ""] + end))
PY
}

# The packed state at 1 MPa, saved one step later (as run_settling.sh does).
run pack --set specimen.minimiser=fire --set 'phases=[{name: packed, stop: {steps: 1}, save_specimen: packed.h5}]'
rows fire_packing pack
from=(--set "specimen={packer: load, file: '$work/pack/packed.h5'}")
# The installation, stopped and saved at 1, 200, 1,000, 3,000, 10,000, 30,000 and 60,000 steps.
phases="[{name: s1, zero_velocities: true, stop: {steps: 1}, save_specimen: s1.h5}"
previous=1
for n in 200 1000 3000 10000 30000 60000; do
  phases="$phases, {name: s$n, controllers: $servo, stop: {steps: $((n - previous))}, save_specimen: s$n.h5}"
  previous=$n
done
run series "${from[@]}" --set "phases=$phases]"
run shipped "${from[@]}" --set "phases=[$install]"
rows install_as_shipped shipped
cp "$work/pack/packed.h5" "$work/packed_shear_zeroed.h5"
$py -c "
import h5py, sys
with h5py.File(sys.argv[1], 'r+') as f:
    for group in ('contacts', 'wall_contacts'):
        s = f[group + '/state'][:]
        s[:, 1] = 0
        f[group + '/state'][...] = s" "$work/packed_shear_zeroed.h5"
run shear_zeroed --set "specimen={packer: load, file: '$work/packed_shear_zeroed.h5'}" --set "phases=[$install]"
rows install_shear_zeroed shear_zeroed
run shipped_chain_fire --set specimen.minimiser=fire --set phases.1.save_specimen=end.h5
rows shipped_chain_fire shipped_chain_fire
for minimiser in damped fire; do
  run "frictionless_$minimiser" --set specimen.minimiser=$minimiser --set 'packing_contact_law={friction: 0}' --set phases.1.save_specimen=end.h5
  rows "frictionless_packing_$minimiser" "frictionless_$minimiser"
done
states=(packed="$work/pack/packed.h5")
for n in 1 200 1000 3000 10000 30000 60000; do states+=("install_step_$n=$work/series/s$n.h5"); done
states+=(install_end="$work/shipped/end.h5" shear_zeroed_end="$work/shear_zeroed/end.h5"
         shipped_chain_fire_end="$work/shipped_chain_fire/end.h5"
         frictionless_damped_end="$work/frictionless_damped/end.h5" frictionless_fire_end="$work/frictionless_fire/end.h5")
$py "$here/slip_fraction.py" 0.1 "${states[@]}" > "$here/slip.csv"
cat "$here/slip.csv" "$runs"
