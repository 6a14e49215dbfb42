# shadebook_warnings(target): strict warnings for shadebook's own code; errors when SHADEBOOK_WERROR.
function(shadebook_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion $<$<BOOL:${SHADEBOOK_WERROR}>:-Werror>)
endfunction()
