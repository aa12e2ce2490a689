function update(run) run.record("x[-]", run.phase_step()) end
