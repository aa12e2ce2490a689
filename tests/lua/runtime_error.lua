function update(run)
  if run.phase_step() >= 50 then error("boom at step " .. run.phase_step()) end
end
