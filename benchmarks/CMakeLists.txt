file(GLOB ADEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ADEM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE adem)
endforeach()
# burgers_bench times the channel update against the closed forms of verification/oracles.
target_link_libraries(burgers_bench PRIVATE adem_oracles)

# Smoke run of B1 and B2 (smaller blocks, fewer steps, both checks, 1 vs 2 threads).
add_test(NAME bench_quick COMMAND b1_b2 --quick)
set_tests_properties(bench_quick PROPERTIES LABELS unit TIMEOUT 60)

# Smoke run of the scaling program (1e3 and 8e3 balls, 1 vs 2 threads: compression carried, same bits).
add_test(NAME scaling_quick COMMAND scaling --sizes 1e3,8e3 --threads 1,2 --work 2e5)
set_tests_properties(scaling_quick PROPERTIES LABELS unit TIMEOUT 60)

# Speed/accuracy of the speed-up tricks on the default specimen (speed_accuracy.md).
# --quick (~20 s): a 30 mm specimen, short tests; exit 1 unless dt 0.8 vs 0.4 and Burger's time
# scaling x 3 stay within 1 %, loading rate x 3 stiffens E by > 5 %, density x 10 gives E_kin/W x 7-13.
target_compile_definitions(speed_accuracy PRIVATE ADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME speed_accuracy_quick COMMAND speed_accuracy --quick --work ${CMAKE_CURRENT_BINARY_DIR}/speed_accuracy_quick)
# 120 s is six times its Release run; the sanitized build runs it 7-8 times slower.
if(ADEM_SANITIZE)
  set_tests_properties(speed_accuracy_quick PROPERTIES LABELS unit TIMEOUT 900)
else()
  set_tests_properties(speed_accuracy_quick PROPERTIES LABELS unit TIMEOUT 120)
endif()
