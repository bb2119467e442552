# tests/dem/wall: see tests/dem/CMakeLists.txt.
set(CHUTE_TEST_LIBS chute_dem_wall)
chute_add_test_executable(test_dem_wall
  test_triangle.cpp
  test_mesh_walls.cpp
  test_plane_walls.cpp
  test_wall_subset.cpp
  test_triangle_grid.cpp)
