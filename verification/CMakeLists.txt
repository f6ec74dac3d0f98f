# Independent oracles: closed forms and the CVODE reference. They never include
# src/laws, so they can disagree with the laws they judge.
file(GLOB ADEM_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracles/*.cpp)
add_library(adem_oracles STATIC ${ADEM_ORACLE_SOURCES})
target_include_directories(adem_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(adem_oracles PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(adem_oracles PUBLIC Eigen3::Eigen GSL::gsl ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB}
  ${SUNDIALS_DENSE_LS_LIB} ${SUNDIALS_DENSE_MAT_LIB})

# The verification suite of `asphalt-dem verify`: the runner and report (suite/), the
# cases (cases/GROUP/CASE.cpp with their shared helpers) and the table of cases.
file(GLOB_RECURSE ADEM_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.cpp)
add_library(adem_verify STATIC ${ADEM_VERIFY_SOURCES})
target_include_directories(adem_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adem_verify PUBLIC adem adem_oracles)
target_compile_definitions(adem_verify PRIVATE ADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
