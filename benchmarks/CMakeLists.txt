file(GLOB ADEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ADEM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE adem)
endforeach()

# Smoke run of B1 and B2 (smaller blocks, fewer steps, both checks, 1 vs 2 threads).
add_test(NAME bench_quick COMMAND b1_b2 --quick)
set_tests_properties(bench_quick PROPERTIES LABELS unit TIMEOUT 60)
