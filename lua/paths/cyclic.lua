-- Cyclic loading with increasing amplitude: load until the axial stress reaches the current peak target,
-- unload to a set stress, reload past the previous peak to the next target; `cycles` times, then finish.
-- args: first_peak, peak_step, unload_to (stresses), velocity (platen speed), cycles.
local loading = true
local target, cycles_done = 0, 0

function begin(run)
  target = run.args.first_peak
  run.set_platen_velocity(run.args.velocity)
  run.log(string.format("cyclic: first target %.4g Pa, unloading to %.4g Pa", target, run.args.unload_to))
end

function update(run)
  local s = run.axial_stress()
  if loading and s >= target then
    loading = false
    run.set_platen_velocity(-run.args.velocity)
  elseif not loading and s <= run.args.unload_to then
    cycles_done = cycles_done + 1
    if cycles_done >= run.args.cycles then
      run.finish()
      return
    end
    loading = true
    target = target + run.args.peak_step
    run.set_platen_velocity(run.args.velocity)
  end
  run.record("loading[-]", loading and 1 or 0)
  run.record("target[Pa]", target)
end
