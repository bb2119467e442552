# Example 05 with the receiving belt 2 m below the pulley centre (receiving_belt.elevation:
# -2.0 m, the only change, made here from the shipped example so the two cannot drift apart).
# The default rock-box floor, 1 m above the belt, then leaves no room for a box under the pulley:
# `chute design` must still report the hood-and-spoon design with its own exit code (0 designed,
# 3 no feasible design; never 2, an input error on design.rock_box.* keys the case never wrote)
# and give the rock box the status "no room for a rock box".
include(${CMAKE_CURRENT_LIST_DIR}/example_copy.cmake)
example_copy("elevation: -5.0 m" "elevation: -2.0 m")
foreach(expected "Head-chute design:" "spoon lip slope" "Rock-box alternative: no room for a rock box")
  string(FIND "${out}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "chute design output lacks '${expected}'\n${out}")
  endif()
endforeach()
string(FIND "${err}" "design.rock_box" at)
if(NOT at LESS 0)
  message(FATAL_ERROR "an error names design.rock_box, a key the case never wrote\n${err}")
endif()
message(STATUS "hood and spoon designed (exit ${rc}); rock box: no room")
