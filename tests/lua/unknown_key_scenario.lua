return {
  contact_law = {name = "linear", kn = 1e6, fricton = 0.5},
  specimen = {packer = "hex_lattice", columns = 4, rows = 4, radius = "1 mm"},
  phases = {{name = "p", stop = {steps = 10}}},
}
