# One executable per tests/**/*_test.cpp, named from its path: tests/lie/so3_test.cpp -> lie_so3_test.
# tests/consumer/ (separate CMake projects) and tests/fuzz/ (libFuzzer targets) are not unit tests.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE liedyn_test_sources CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER liedyn_test_sources EXCLUDE REGEX "^(consumer|fuzz)/")
list(SORT liedyn_test_sources)

foreach(source IN LISTS liedyn_test_sources)
  string(REGEX REPLACE "\\.cpp$" "" name "${source}")
  string(REPLACE "/" "_" name "${name}")
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE liedyn::liedyn GTest::gtest_main liedyn_test_options)
  # *_long_test executables are always built (so they cannot rot) but run only on request, one
  # ctest entry per TEST() so that `ctest -j` runs them side by side.
  if(source MATCHES "_long_test\\.cpp$")
    if(LIEDYN_LONG_TESTS)
      gtest_add_tests(TARGET ${name} SOURCES ${source} TEST_PREFIX "${name}." TEST_LIST long_tests)
      set_tests_properties(${long_tests} PROPERTIES LABELS long TIMEOUT 1800)
    endif()
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS unit)
  endif()
endforeach()

# Every header in a TU built as flight code is: no exceptions, no RTTI, no heap (STYLE.md §6).
# EIGEN_NO_MALLOC asserts on any allocation, and -UNDEBUG keeps that assert in Release.
add_executable(all_headers_noexcept all_headers_noexcept.cpp)
target_link_libraries(all_headers_noexcept PRIVATE liedyn::liedyn liedyn_warnings)
target_compile_definitions(all_headers_noexcept PRIVATE EIGEN_NO_MALLOC)
if(NOT MSVC)
  target_compile_options(all_headers_noexcept PRIVATE -fno-exceptions -fno-rtti -UNDEBUG)
endif()
add_test(NAME all_headers_noexcept COMMAND all_headers_noexcept)
set_tests_properties(all_headers_noexcept PROPERTIES LABELS unit)

# Consumer tests: liedyn used by a separate project through find_package (after an install into
# a prefix under this build tree), add_subdirectory and FetchContent (SOURCE_DIR, no network).
foreach(kind IN ITEMS find_package add_subdirectory fetchcontent)
  add_test(NAME consumer_${kind}
    COMMAND ${CMAKE_COMMAND}
      -DKIND=${kind}
      -DLIEDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/${kind}
      -DCONFIG=$<CONFIG>
      "-DGENERATOR=${CMAKE_GENERATOR}"
      "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DEIGEN3_DIR=${Eigen3_DIR}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_${kind} PROPERTIES LABELS consumer)
endforeach()
