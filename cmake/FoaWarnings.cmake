# foa_set_warnings(target): the warning level every foa target is held to.
function(foa_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
