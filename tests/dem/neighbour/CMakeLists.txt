# tests/dem/neighbour: see tests/dem/CMakeLists.txt. Neighbour search against brute force, no
# physics.
set(CHUTE_TEST_LIBS chute_dem_neighbour)
chute_add_test_executable(test_dem_neighbour test_neighbour.cpp)
