function update(run)
  run.set_servo_stress(-5)
end
