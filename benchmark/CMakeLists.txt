# benchmark binaries
