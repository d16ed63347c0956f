file(GLOB fragments ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(fragment ${fragments})
  include(${fragment})
endforeach()
