function update(run)
  if then
end
