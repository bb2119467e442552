cmake_minimum_required(VERSION 3.25)
project(chute VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHUTE_BUILD_TESTS "Build the doctest suites" ON)
set(CHUTE_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ChuteDefaults)

# Dependencies (Debian 12 packages, installed by scripts/setup). The heavy ones (SUNDIALS, CGAL,
# MPI) are found in, and linked PRIVATE to, the one module that uses them; see docs/ARCHITECTURE.md.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(core)
add_subdirectory(design)
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(calibration)
add_subdirectory(verification)
add_subdirectory(app)
add_subdirectory(bench)

# `chute --version`: the project version above and the git revision, written at every build into a
# generated source (never committed) so a new commit or an edit shows without re-configuring.
set(chute_revision_source ${CMAKE_BINARY_DIR}/generated/chute_revision.cpp)
set(chute_revision_command ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT=${chute_revision_source} -DVERSION=${PROJECT_VERSION}
    -P ${PROJECT_SOURCE_DIR}/cmake/ChuteRevision.cmake)
execute_process(COMMAND ${chute_revision_command}) # present before the first build
add_custom_target(chute_revision COMMAND ${chute_revision_command}
                  BYPRODUCTS ${chute_revision_source} VERBATIM)
target_sources(chute PRIVATE ${chute_revision_source})
add_dependencies(chute chute_revision)

# `cmake --install build/release [--prefix DIR]` (default /usr/local, on root's PATH): the chute
# command and its bash completion, where bash-completion looks for it (XDG_DATA_DIRS).
include(GNUInstallDirs)
install(TARGETS chute RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES app/completion/chute.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME chute)
# The example library of ores and liners that `chute init` cases include.
install(DIRECTORY examples/library/ DESTINATION ${CMAKE_INSTALL_DATADIR}/chute/library)

if(CHUTE_BUILD_TESTS)
  enable_testing()
  find_package(doctest REQUIRED)
  add_subdirectory(tests)
endif()
