# dem/io: see dem/CMakeLists.txt. Filled in by its own change.
