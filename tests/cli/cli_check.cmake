# Shared by the CLI test scripts (include() it): check(<failure text> <condition...>) records
# the text in the list `failures` when the condition is false; each script ends by failing when
# `failures` is not empty.
set(failures "")
function(check text)
  if(NOT (${ARGN}))
    list(APPEND failures "${text}")
    set(failures "${failures}" PARENT_SCOPE)
    message(STATUS "FAIL: ${text}")
  endif()
endfunction()
