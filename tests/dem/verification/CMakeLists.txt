# tests/dem/verification: see tests/dem/CMakeLists.txt.
