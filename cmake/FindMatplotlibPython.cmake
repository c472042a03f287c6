# find_matplotlib_python(<var>): sets <var> to a Python 3 interpreter that can import matplotlib.
#
# The python3 first on PATH may be a pyenv without matplotlib, so the candidates are
# CMake's FindPython3 result, then every python3 on PATH, then the system /usr/bin/python3;
# the first that imports matplotlib wins. <var> is empty (and plots are skipped) if none does.
function(find_matplotlib_python var)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  set(candidates ${Python3_EXECUTABLE})
  execute_process(COMMAND which -a python3 OUTPUT_VARIABLE on_path OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  string(REPLACE "\n" ";" on_path "${on_path}")
  list(APPEND candidates ${on_path} /usr/bin/python3)
  list(REMOVE_DUPLICATES candidates)
  foreach(python IN LISTS candidates)
    if(EXISTS "${python}")
      execute_process(COMMAND "${python}" -c "import matplotlib" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
      if(NOT failed)
        message(STATUS "Python with matplotlib (for plots): ${python}")
        set(${var} "${python}" PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  message(WARNING "No Python 3 with matplotlib found (tried: ${candidates}); graindamp will skip plots.")
  set(${var} "" PARENT_SCOPE)
endfunction()
