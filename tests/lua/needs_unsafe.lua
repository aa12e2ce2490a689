function update(run)
  run.log("HOME is " .. tostring(os.getenv("HOME")))
end
