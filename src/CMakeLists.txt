# The engine library: every layer below app/ (core, bodies, geometry, laws,
# detect, engine, io, specimen, lab). Layers look down only.
file(GLOB_RECURSE ADEM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bodies/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/laws/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/detect/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/specimen/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lab/*.cpp)
add_library(adem STATIC ${ADEM_SOURCES})
target_include_directories(adem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${SUNDIALS_INCLUDE_DIR} ${GNUPLOT_IOSTREAM_INCLUDE_DIR} ${CLI11_INCLUDE_DIR})
target_include_directories(adem SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(adem PUBLIC Eigen3::Eigen GSL::gsl tomlplusplus::tomlplusplus
  ${HDF5_C_LIBRARIES} ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB}
  Boost::iostreams Boost::system Boost::filesystem)
# Closed forms of verification/oracles: io/run.cpp writes them as reference history
# columns ([output] reference) next to the simulated ones; benchmarks use them too.
target_link_libraries(adem PUBLIC adem_oracles)
target_compile_definitions(adem PUBLIC ADEM_VERSION="${PROJECT_VERSION}")
if(ADEM_OPENMP)
  target_link_libraries(adem PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(asphalt-dem app/main.cpp)
target_link_libraries(asphalt-dem PRIVATE adem)
