# Every tests/**/X_test.cpp is one GoogleTest program; its tests are registered
# with CTest one by one. Tests labelled "long" (names ending in _long_test.cpp)
# stay out of the default run: ctest -L long runs them.
# Every test runs with its own TMPDIR, emptied by the fixture test scratch.setup before the
# tests and checked empty by scratch.check after them: a test that leaves a file behind fails
# the run (other programs' files in the system /tmp do not count).
include(GoogleTest)
set(ADEM_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
add_test(NAME scratch.setup COMMAND ${CMAKE_COMMAND} -DMODE=setup -DDIR=${ADEM_TEST_TMPDIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/support/scratch_check.cmake)
add_test(NAME scratch.check COMMAND ${CMAKE_COMMAND} -DMODE=check -DDIR=${ADEM_TEST_TMPDIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/support/scratch_check.cmake)
set_tests_properties(scratch.setup PROPERTIES FIXTURES_SETUP adem_tmpdir LABELS "unit;long")
set_tests_properties(scratch.check PROPERTIES FIXTURES_CLEANUP adem_tmpdir LABELS "unit;long")
file(GLOB_RECURSE ADEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB ADEM_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(adem_test_support STATIC ${ADEM_TEST_SUPPORT})
target_include_directories(adem_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adem_test_support PUBLIC adem adem_oracles GTest::gtest)
target_compile_definitions(adem_test_support PUBLIC
  ADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ADEM_CLI="$<TARGET_FILE:asphalt-dem>"
  ADEM_BUILD_DIR="${PROJECT_BINARY_DIR}" ADEM_CMAKE="${CMAKE_COMMAND}")
foreach(src ${ADEM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE adem_test_support GTest::gtest_main)
  add_dependencies(${name} asphalt-dem)
  if(src MATCHES "/verify/")   # tests of the verification suite link its cases
    target_link_libraries(${name} PRIVATE adem_verify)
  endif()
  if(name MATCHES "_long_test$")
    set(label long)
  else()
    set(label unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label}
                       ENVIRONMENT TMPDIR=${ADEM_TEST_TMPDIR} FIXTURES_REQUIRED adem_tmpdir)
endforeach()
