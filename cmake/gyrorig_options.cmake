# Common warning and sanitizer flags, applied per target with gyrorig_target_options().
function(gyrorig_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(GYRORIG_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GYRORIG_SANITIZE)
    # UBSan stops at its first report (by default it prints and goes on), so a test fails.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Targets whose sources include Simbody headers.
function(gyrorig_simbody_cxx17 target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
endfunction()
