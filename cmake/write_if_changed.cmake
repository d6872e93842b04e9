# selfmodel_write_if_changed(FILE TEXT): writes TEXT to FILE only if FILE does not already hold
# exactly TEXT, so that a generated source keeps its time stamp (and nothing relinks) when its
# content is unchanged. Included by the build-time generators (source_hash.cmake, git_revision.cmake).
function(selfmodel_write_if_changed file text)
  set(old "")
  if(EXISTS ${file})
    file(READ ${file} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${file} "${text}")
  endif()
endfunction()
