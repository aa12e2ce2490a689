-- A biaxial stress path at constant mean stress p = (σ_axial + σ_lateral)/2: the platens load at a constant
-- velocity while the side walls' servo target follows σ_lateral = 2p − σ_axial. Ends at `axial_strain`.
-- args: mean_stress, axial_strain.
function update(run)
  local p = run.args.mean_stress
  local lateral = 2 * p - run.axial_stress()
  run.set_servo_stress(math.max(lateral, 0.05 * p), {"left", "right"})
  run.record("mean_stress[Pa]", run.mean_stress())
  if run.axial_strain() >= run.args.axial_strain then run.finish() end
end
