# The car-side check: a source of a car-side node (what would run on the van's
# computer) must not include a simulator header ("autodrive/sim/...").
# Included by ros/CMakeLists.txt (autodrive_check_car_side(FILES...): a
# violation stops the configure step, and so the build), or run on its own:
#   cmake -DFILES="a.cpp;b.hpp" -P ros/cmake/car_side_check.cmake   (exit code 1 on a violation)
function(autodrive_check_car_side)
  foreach(f ${ARGN})
    file(STRINGS ${f} _sim_includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]autodrive/sim/")
    if(_sim_includes)
      message(FATAL_ERROR "${f} is car-side and includes the simulator (${_sim_includes}): "
        "car-side nodes may use autodrive::stack and below, never autodrive/sim/ headers")
    endif()
  endforeach()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
  autodrive_check_car_side(${FILES})
endif()
