local socket = require("socket.core")
function update(run) end
