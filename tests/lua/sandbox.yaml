# A tiny specimen whose only phase is driven by the script given with --set phases.0.lua.script=...
contact_law: {name: linear, kn: 1.0e6, friction: 0.5}
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
recorders: [{kind: series, every: 5}]
phases:
  - name: scripted
    controllers: [{kind: platen, walls: [top], velocity: 1 mm/s}, {kind: servo_wall, walls: [left, right], stress: 1 kPa}]
    lua: {script: ok.lua, every: 10, columns: ["x[-]"]}
    stop: {steps: 200}
