# dem/contact: see dem/CMakeLists.txt. Filled in by its own change.
