function update(run)
  local f = io.open("/tmp/rockdem_escaped", "w")
end
