# GoogleTest as GTest::gtest and GTest::gtest_main on every supported CMake:
# GoogleTest's own package config first (Debian's and Ubuntu's googletest
# ship it); else CMake's FindGTest, which names its targets so only from 3.20
# on (GTest::GTest and GTest::Main before).
find_package(GTest CONFIG QUIET)
if(NOT TARGET GTest::gtest)
  find_package(GTest REQUIRED)
  if(NOT TARGET GTest::gtest)
    add_library(GTest::gtest INTERFACE IMPORTED)
    set_target_properties(GTest::gtest PROPERTIES INTERFACE_LINK_LIBRARIES GTest::GTest)
    add_library(GTest::gtest_main INTERFACE IMPORTED)
    set_target_properties(GTest::gtest_main PROPERTIES INTERFACE_LINK_LIBRARIES "GTest::Main;GTest::GTest")
  endif()
endif()
