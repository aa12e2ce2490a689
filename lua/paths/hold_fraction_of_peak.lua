-- Load to a fraction of the peak stress of an earlier run, then hold that stress constant (a creep-style
-- hold): the platens' velocity follows the stress error. Pass the earlier run's peak axial stress with
-- --set phases.N.lua.args.peak=... (its series.csv or report has it).
-- args: peak, fraction, velocity (loading speed), hold_steps.
local holding, hold_start = false, 0

function update(run)
  local target = run.args.fraction * run.args.peak
  local s = run.axial_stress()
  if not holding and s >= target then
    holding, hold_start = true, run.phase_step()
    run.log(string.format("hold: reached %.4g Pa at step %d", s, run.step()))
  end
  if holding then
    -- Full loading speed for a 2 % error, proportionally less closer in; unloading when above.
    local v = run.args.velocity * (target - s) / (0.02 * target)
    local vmax = run.args.velocity
    run.set_platen_velocity(math.max(-vmax, math.min(vmax, v)))
    if run.phase_step() - hold_start >= run.args.hold_steps then run.finish() end
  end
  run.record("holding[-]", holding and 1 or 0)
  run.record("target[Pa]", target)
end
