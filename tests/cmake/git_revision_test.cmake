# Checks cmake/git_revision.cmake on a scratch repository: outside git it writes "unknown"; in a
# checkout it names HEAD, follows a new commit without any re-configure, marks modified tracked
# files "-dirty", and leaves the file untouched when nothing changed.
# Run with cmake -DSCRIPT=<cmake/git_revision.cmake> -DWORK=<scratch dir> -P this file.
if(NOT SCRIPT OR NOT WORK)
  message(FATAL_ERROR "expected -DSCRIPT=... -DWORK=...")
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/repo)

function(revision out)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK}/repo -DOUT=${WORK}/out.cpp -P ${SCRIPT}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git_revision.cmake failed (${rc}): ${err}")
  endif()
  file(READ ${WORK}/out.cpp text)
  string(REGEX MATCH "return \"([^\"]*)\"" _ "${text}")
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

function(git)
  execute_process(COMMAND git -c user.name=t -c user.email=t@t ${ARGN} WORKING_DIRECTORY ${WORK}/repo
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git ${ARGN} failed: ${err}")
  endif()
  set(git_out "${out}" PARENT_SCOPE)
endfunction()

# GIT_CEILING_DIRECTORIES keeps git from finding the build tree's own checkout above WORK.
set(ENV{GIT_CEILING_DIRECTORIES} ${WORK})
revision(r)
if(NOT r STREQUAL "unknown")
  message(FATAL_ERROR "outside a git checkout: expected \"unknown\", found \"${r}\"")
endif()

git(init -q)
file(WRITE ${WORK}/repo/a.txt "1\n")
git(add a.txt)
git(commit -q -m one)
git(rev-parse --short=12 HEAD)
set(head1 "${git_out}")
revision(r)
if(NOT r STREQUAL head1)
  message(FATAL_ERROR "after the first commit: expected \"${head1}\", found \"${r}\"")
endif()
file(TIMESTAMP ${WORK}/out.cpp t1 "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
revision(r)
file(TIMESTAMP ${WORK}/out.cpp t2 "%s")
if(NOT t1 STREQUAL t2)
  message(FATAL_ERROR "the file was rewritten although the revision did not change")
endif()

file(WRITE ${WORK}/repo/a.txt "2\n")
revision(r)
if(NOT r STREQUAL "${head1}-dirty")
  message(FATAL_ERROR "with a modified tracked file: expected \"${head1}-dirty\", found \"${r}\"")
endif()

git(commit -q -a -m two)
git(rev-parse --short=12 HEAD)
set(head2 "${git_out}")
revision(r)
if(NOT r STREQUAL head2 OR head2 STREQUAL head1)
  message(FATAL_ERROR "after a second commit: expected \"${head2}\" (not \"${head1}\"), found \"${r}\"")
endif()
message(STATUS "git_revision.cmake: unknown outside git, follows commits, marks -dirty, stable")
