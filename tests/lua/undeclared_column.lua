function update(run)
  run.record("nope", 1)
end
