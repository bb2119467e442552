# tests/dem/io: see tests/dem/CMakeLists.txt. VTK/CSV/STL round trips and the LIGGGHTS export's
# script content (no LIGGGHTS needed).
set(CHUTE_TEST_LIBS chute_dem_io)
chute_add_test_executable(test_dem_io
  test_vtk.cpp
  test_time_series.cpp
  test_stl.cpp
  test_liggghts_export.cpp)
