-- The default biaxial scenario written in Lua: the file returns the same table as
-- scenarios/biaxial_granular.yaml, so both run identically. In Lua, loops and functions can build the table
-- (see biaxial_confinements.lua for the same test at several confining stresses).
local rockdem = require("rockdem")

local confining = 1e6  -- Pa

return {
  name = "biaxial_granular",
  seed = 42,
  thickness = "1 m",
  material = {density = "2650 kg/m^3"},
  contact_law = {name = "linear", modulus = "500 MPa", stiffness_ratio = 2.5, friction = 0.5},
  packing_contact_law = {friction = 0.1},
  integration = {safety = 0.8, local_damping = 0.7},
  specimen = {
    packer = "radius_expansion", width = "58 mm", height = "116 mm",
    r_min = "0.5 mm", r_max = "0.83 mm", porosity = 0.16, stress = "0.1 MPa",
  },
  recorders = {{kind = "series", every = 500}},
  phases = {
    {
      name = "consolidate",
      controllers = {{kind = "servo_wall", walls = {"left", "right", "bottom", "top"}, stress = confining}},
      stop = {equilibrium = 1.0e-3, servo_tolerance = 0.005, max_steps = 200000},
      save_specimen = "specimen.h5",
    },
    {
      name = "shear",
      controllers = {
        {kind = "servo_wall", walls = {"left", "right"}, stress = confining, gain = 0.9},
        {kind = "platen", walls = {"top", "bottom"}, velocity = rockdem.quantity(0.05, "m/s")},
      },
      stop = {axial_strain = 0.10},
    },
  },
}
