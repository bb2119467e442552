# tests/dem/neighbour: see tests/dem/CMakeLists.txt.
