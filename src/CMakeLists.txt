# The engine library `adem`: every layer of src/ below app/, in the order the
# include-layer test (tests/app/layers_test.cpp) enforces and README.md lists. It does
# not link the verification oracles: the product never depends on what judges it.
set(ADEM_LAYERS core bodies geometry laws world detect engine lab specimen io drivers)
set(ADEM_SOURCES)
foreach(layer ${ADEM_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  list(APPEND ADEM_SOURCES ${layer_sources})
endforeach()
add_library(adem STATIC ${ADEM_SOURCES})
target_include_directories(adem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GNUPLOT_IOSTREAM_INCLUDE_DIR})
target_include_directories(adem SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(adem PUBLIC Eigen3::Eigen GSL::gsl tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES}
  Boost::iostreams Boost::system Boost::filesystem)
target_compile_definitions(adem PUBLIC ADEM_VERSION="${PROJECT_VERSION}")
if(ADEM_OPENMP)
  target_link_libraries(adem PUBLIC OpenMP::OpenMP_CXX)
endif()

# The program: app/main.cpp hosts `verify`, so it alone links the verification suite.
add_executable(asphalt-dem app/main.cpp)
target_include_directories(asphalt-dem PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(asphalt-dem PRIVATE adem adem_verify)
