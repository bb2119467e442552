# tests/dem/io: see tests/dem/CMakeLists.txt.
