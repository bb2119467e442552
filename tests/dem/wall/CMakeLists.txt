# tests/dem/wall: see tests/dem/CMakeLists.txt.
