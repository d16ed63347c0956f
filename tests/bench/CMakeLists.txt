# Each folder's benchmarks live in their own sub-folder.
foreach(part objects quality planning robots sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
