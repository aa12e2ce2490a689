local size = 4
local broken = nil + 1
return {}
