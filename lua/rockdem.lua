-- rockdem.lua: helpers for scenarios and loading-path scripts written in Lua. `require("rockdem")` finds it
-- from any script (the sandbox's require looks in the script's folder and in this folder).
--
-- The engine gives a phase script one table, `run`, passed to update(run) and begin(run):
--   read:  run.step(), run.phase_step(), run.time(), run.axial_strain(), run.lateral_strain(),
--          run.volumetric_strain(), run.axial_stress(), run.lateral_stress(), run.deviator(),
--          run.mean_stress(), run.wall_stress(name), run.stress_tensor() -> {xx, yy, xy},
--          run.bonds() -> {intact, broken, tension, shear, rolling, compression, combined},
--          run.peak() (largest deviator of the phase so far), run.kinetic_energy(), run.unbalanced_ratio(),
--          run.args (the phase's lua.args, quantities in SI)
--   set:   run.set_platen_velocity(v [, walls]), run.set_servo_stress(s [, walls]) (numbers in SI or strings
--          with units, "2 MPa"), run.set_damping(alpha)
--   other: run.finish() ends the phase, run.record(column, value) writes a declared column of series.csv,
--          run.log(text) writes a line to log.txt
local rockdem = {}

rockdem.kPa, rockdem.MPa, rockdem.GPa = 1e3, 1e6, 1e9
rockdem.mm, rockdem.um = 1e-3, 1e-6

-- "2 MPa"-style text for a value in SI, for scenario tables written in Lua.
function rockdem.quantity(value, unit)
  return string.format("%.17g %s", value, unit)
end

function rockdem.clamp(x, lo, hi)
  if x < lo then return lo elseif x > hi then return hi else return x end
end

-- A shallow copy with some keys replaced: build variants of one scenario table in a loop.
function rockdem.with(base, changes)
  local out = {}
  for k, v in pairs(base) do out[k] = v end
  for k, v in pairs(changes or {}) do out[k] = v end
  return out
end

return rockdem
