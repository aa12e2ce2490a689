local chunk, err = load(string.dump(function() return 1 end))
assert(chunk, err)
function update(run) end
