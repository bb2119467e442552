# dem/ is the MPI-parallel DEM solver (issues 6 and 7). Nothing is built here yet.
