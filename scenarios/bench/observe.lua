-- For the benchmark of script cost: reads what a loading-path script reads and sets what it sets.
function update(run)
  local s = run.axial_stress()
  run.set_platen_velocity(0.05)
  run.record("axial[Pa]", s)
end
