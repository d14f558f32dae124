# Warnings for griplab's own targets (not for third-party headers, which are SYSTEM includes).
function(griplab_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor
                                           # GCC 12 reports false positives inside Eigen
                                           -Wno-maybe-uninitialized)
  if(GRIPLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GRIPLAB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
