# dem/neighbour: see dem/CMakeLists.txt. Filled in by its own change.
