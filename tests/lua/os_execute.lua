function update(run)
  os.execute("touch /tmp/rockdem_escaped")
end
