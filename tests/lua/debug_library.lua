function update(run)
  debug.getregistry()
end
