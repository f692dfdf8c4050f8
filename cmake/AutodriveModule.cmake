# autodrive_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#
# Creates library target autodrive_<name> (alias autodrive::<name>, exported as
# autodrive::<name>), with public headers in include/autodrive/<name>/, C++17,
# the project's warning and sanitizer flags, and install rules.

# Build-only flags shared by every target of the project; never exported.
add_library(autodrive_build_flags INTERFACE)
target_compile_options(autodrive_build_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<BOOL:${AUTODRIVE_WERROR}>>:-Werror>)
if(AUTODRIVE_SANITIZE)
  string(REPLACE ";" "," _autodrive_san "${AUTODRIVE_SANITIZE}")
  target_compile_options(autodrive_build_flags INTERFACE
    -fsanitize=${_autodrive_san} -fno-omit-frame-pointer -fno-sanitize-recover=all
    # GCC 12's flow analysis gives false maybe-uninitialized reports inside
    # libstdc++ (std::function in <regex>) when sanitizers instrument the code.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(autodrive_build_flags INTERFACE -fsanitize=${_autodrive_san})
endif()


function(autodrive_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target autodrive_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(autodrive::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    OUTPUT_NAME autodrive_${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    POSITION_INDEPENDENT_CODE ON
    # Installed modules find each other beside themselves.
    INSTALL_RPATH "$ORIGIN")
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target}
    PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:autodrive_build_flags>)
  install(TARGETS ${target} EXPORT autodriveTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY AUTODRIVE_MODULES ${target})
endfunction()
