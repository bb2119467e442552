# chute_target_defaults(target): warnings as errors on project targets only. Third-party headers
# come in through imported targets, which CMake marks SYSTEM, so their warnings do not block us.
function(chute_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
    -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough -Wduplicated-cond -Wlogical-op
    # No code of ours reads errno after a math call; without this every std::sqrt in the DEM
    # pair loop is followed by a compare and a branch to the libm call that would set it.
    -fno-math-errno)
  set_target_properties(${target} PROPERTIES COMPILE_WARNING_AS_ERROR ON)
endfunction()

if(CHUTE_SANITIZE)
  # One flag set for the whole build so the sanitizer runtime sees every frame of ours. -O1, as
  # the AddressSanitizer documentation recommends: at -O0 the DEM rigs run about 28x slower than
  # Release, which put the sanitized test run past its time budget; asserts stay on. GCC 12 at
  # -O1 with ASan reports maybe-uninitialized inside libstdc++'s std::regex and std::function
  # (false positives the Release build, which keeps the warning as an error, does not give).
  add_compile_options(-fsanitize=${CHUTE_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -O1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${CHUTE_SANITIZE})
endif()
