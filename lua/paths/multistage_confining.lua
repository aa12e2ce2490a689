-- Multi-stage biaxial test on one specimen: shear at the first confining stress until the deviator has
-- fallen a little past its peak (or the stage's strain limit), then step the confinement up and shear
-- again; after the last stage, finish. args: confining (a list of stresses), drop (fraction below the
-- stage's peak that ends a stage), stage_strain (strain limit of a stage), min_strain (strain a stage
-- runs before its peak counts: the noise of the first steps is not a peak; default 0.5 %).
local stage, stage_peak, stage_start_strain = 1, 0, 0

local function start_stage(run)
  run.set_servo_stress(run.args.confining[stage], {"left", "right"})
  stage_peak, stage_start_strain = 0, run.axial_strain()
  run.log(string.format("stage %d: confining %.4g Pa", stage, run.args.confining[stage]))
end

function begin(run) start_stage(run) end

function update(run)
  local q = run.deviator()
  stage_peak = math.max(stage_peak, q)
  local strain = run.axial_strain() - stage_start_strain
  local past_peak = strain >= (run.args.min_strain or 0.005) and q < (1 - run.args.drop) * stage_peak
  if past_peak or strain >= run.args.stage_strain then
    if stage == #run.args.confining then run.finish() return end
    stage = stage + 1
    start_stage(run)
  end
  run.record("stage[-]", stage)
  run.record("confining_target[Pa]", run.args.confining[stage])
end
