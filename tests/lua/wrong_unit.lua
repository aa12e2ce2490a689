function update(run)
  run.set_platen_velocity("3 MPa")
end
