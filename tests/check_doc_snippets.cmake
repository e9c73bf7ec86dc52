# cmake -DDOCS=<directory> -DCXX=... -DINCLUDE=... -DEIGEN=... -DWORK=... -P check_doc_snippets.cmake
# Every C++ block (```cpp) of every DOCS/*.md page must compile as C++20 (-fsyntax-only):
# - a block with an #include line or a main function is a whole program: it is compiled as a
#   translation unit of its own, as it stands;
# - every other block is put in a namespace of its own, with `using namespace hamilton;`,
#   after `#include <hamilton/hamilton.hpp>`, and all of these are compiled as one
#   translation unit.
# A block is left out only when the line right before its fence is
#   <!-- snippet: no-compile: <the reason> -->
# (the reason is required). #line directives point compiler errors at the page and line.
# The number of compiled blocks must not fall below MIN_BLOCKS, so that text moving
# between pages (or a block losing its ```cpp) cannot drop checks silently: when blocks
# are added, raise it to the count printed at the end.
cmake_minimum_required(VERSION 3.25)
set(MIN_BLOCKS 49)

foreach(var DOCS CXX INCLUDE EIGEN WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_doc_snippets: pass -D${var}=...")
  endif()
endforeach()
if(NOT IS_DIRECTORY "${DOCS}")
  message(FATAL_ERROR "check_doc_snippets: DOCS=${DOCS} is not a directory")
endif()
file(GLOB pages LIST_DIRECTORIES false "${DOCS}/*.md")
list(SORT pages)
if(NOT pages)
  message(FATAL_ERROR "check_doc_snippets: no *.md files in ${DOCS}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

set(fence "```cpp\n")
set(fragments "#include <hamilton/hamilton.hpp>\n")
set(n_fragments 0)
set(n_programs 0)
set(n_skipped 0)
set(programs "")
set(problems "")

# Number of newlines in a string, in `out`.
function(count_newlines text out)
  string(REGEX MATCHALL "\n" nl "${text}")
  list(LENGTH nl n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()

foreach(page IN LISTS pages)
  file(READ "${page}" text)
  get_filename_component(name "${page}" NAME_WE)
  string(MAKE_C_IDENTIFIER "${name}" id)
  # A leading newline, so that every fence at the start of a line is "\n```cpp\n"; `line`
  # is the line number of the first character of `rest` (the artificial line is 0).
  set(rest "\n${text}")
  set(line 0)
  set(k 0)
  while(TRUE)
    string(FIND "${rest}" "\n${fence}" b)
    if(b EQUAL -1)
      break()
    endif()
    math(EXPR k "${k} + 1")
    string(SUBSTRING "${rest}" 0 ${b} before)
    count_newlines("${before}" nb)
    math(EXPR fence_line "${line} + ${nb} + 1")
    math(EXPR code_line "${fence_line} + 1")
    # The line before the fence (a no-compile marker, or anything else).
    string(FIND "${before}" "\n" p REVERSE)
    if(p EQUAL -1)
      set(previous "${before}")
    else()
      math(EXPR p "${p} + 1")
      string(SUBSTRING "${before}" ${p} -1 previous)
    endif()
    string(STRIP "${previous}" previous)
    # The code: from after the fence to the newline before the closing fence.
    string(LENGTH "${fence}" fl)
    math(EXPR start "${b} + 1 + ${fl}")
    string(SUBSTRING "${rest}" ${start} -1 rest)
    if(rest MATCHES "^```")
      set(e -1)
      set(block "")
      set(after 3)
    else()
      string(FIND "${rest}" "\n```" e)
      if(e EQUAL -1)
        list(APPEND problems "${page}:${fence_line}: C++ block without a closing fence")
        break()
      endif()
      math(EXPR keep "${e} + 1")
      string(SUBSTRING "${rest}" 0 ${keep} block)
      math(EXPR after "${e} + 4")
    endif()
    string(SUBSTRING "${rest}" 0 ${after} consumed)
    string(SUBSTRING "${rest}" ${after} -1 rest)
    count_newlines("${consumed}" nc)
    math(EXPR line "${code_line} + ${nc}")
    set(where "${page}:${fence_line}")

    if(previous MATCHES "^<!-- *snippet")
      if(previous MATCHES "^<!-- snippet: no-compile: *([^ ].*[^ ]) *-->$")
        math(EXPR n_skipped "${n_skipped} + 1")
        message(STATUS "left out: ${where} (${CMAKE_MATCH_1})")
        continue()
      endif()
      list(APPEND problems
           "${where}: malformed marker, write <!-- snippet: no-compile: <reason> -->")
      continue()
    endif()
    if(block MATCHES "(^|\n)[ \t]*#[ \t]*include" OR block MATCHES "(^|\n)[ \t]*int[ \t]+main[ \t]*\\(")
      math(EXPR n_programs "${n_programs} + 1")
      set(source "${WORK}/${id}_${k}.cpp")
      file(WRITE "${source}" "#line ${code_line} \"${page}\"\n${block}")
      list(APPEND programs "${source}")
    else()
      math(EXPR n_fragments "${n_fragments} + 1")
      string(APPEND fragments
             "namespace ${id}_${k} {\nusing namespace hamilton;\n#line ${code_line} \"${page}\"\n${block}}\n")
    endif()
  endwhile()
endforeach()

if(problems)
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "check_doc_snippets:\n  ${text}")
endif()

set(flags -std=c++20 -fsyntax-only "-I${INCLUDE}" "-I${EIGEN}")
set(failed "")
file(WRITE "${WORK}/fragments.cpp" "${fragments}")
execute_process(COMMAND "${CXX}" ${flags} "${WORK}/fragments.cpp" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  list(APPEND failed "${WORK}/fragments.cpp (the ${n_fragments} blocks that are not whole programs)")
endif()
foreach(source IN LISTS programs)
  execute_process(COMMAND "${CXX}" ${flags} "${source}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(APPEND failed "${source}")
  endif()
endforeach()
if(failed)
  list(JOIN failed "\n  " text)
  message(FATAL_ERROR "documentation snippets that do not compile (errors above, by page and line):\n  ${text}")
endif()

math(EXPR total "${n_fragments} + ${n_programs}")
if(total LESS MIN_BLOCKS)
  message(FATAL_ERROR "only ${total} C++ blocks compiled in ${DOCS}/*.md, fewer than the "
                      "floor of ${MIN_BLOCKS}: a block was lost or marked no-compile")
endif()
message(STATUS "${total} documentation C++ blocks compile (${n_fragments} fragments, "
               "${n_programs} whole programs; ${n_skipped} left out; floor ${MIN_BLOCKS})")
