# tests/dem/contact: see tests/dem/CMakeLists.txt.
