-- One biaxial test at several confining stresses, built in a loop: each confinement is a consolidation
-- phase followed by a shear phase on the same packing, saved specimens named by the stress. Run with
-- rockdem run scenarios/lua/biaxial_confinements.lua
local rockdem = require("rockdem")

local phases = {}
for _, mpa in ipairs({0.5, 1, 2}) do
  local s = mpa * rockdem.MPa
  phases[#phases + 1] = {
    name = string.format("consolidate_%gMPa", mpa),
    controllers = {{kind = "servo_wall", walls = {"left", "right", "bottom", "top"}, stress = s}},
    stop = {equilibrium = 1.0e-3, servo_tolerance = 0.005, max_steps = 200000},
  }
  phases[#phases + 1] = {
    name = string.format("shear_%gMPa", mpa),
    controllers = {
      {kind = "servo_wall", walls = {"left", "right"}, stress = s, gain = 0.9},
      {kind = "platen", walls = {"top", "bottom"}, velocity = "0.05 m/s"},
    },
    stop = {axial_strain = 0.03},
  }
end

return {
  name = "biaxial_confinements",
  seed = 7,
  material = {density = "2650 kg/m^3"},
  contact_law = {name = "linear", modulus = "500 MPa", friction = 0.5},
  packing_contact_law = {friction = 0.1},
  specimen = {packer = "radius_expansion", width = "20 mm", height = "40 mm", r_min = "0.5 mm",
              r_max = "0.83 mm", stress = "0.1 MPa"},
  phases = phases,
}
