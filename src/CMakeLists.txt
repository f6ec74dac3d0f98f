# The engine library `adem`: every layer of src/ below app/, in the order the
# include-layer test (tests/app/layers_test.cpp) enforces and README.md lists. It does
# not link the verification oracles: the product never depends on what judges it.
set(ADEM_LAYERS core bodies geometry laws world detect engine lab specimen io drivers)
set(ADEM_SOURCES)
foreach(layer ${ADEM_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  list(APPEND ADEM_SOURCES ${layer_sources})
endforeach()
# The commit the program is built from, read at every build (src/version.cmake).
set(ADEM_COMMIT_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(adem_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${ADEM_COMMIT_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${ADEM_COMMIT_SOURCE}
  COMMENT "Reading the commit of the source tree")
add_library(adem STATIC ${ADEM_SOURCES} ${ADEM_COMMIT_SOURCE})
add_dependencies(adem adem_build_commit)
target_include_directories(adem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GNUPLOT_IOSTREAM_INCLUDE_DIR})
target_include_directories(adem SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(adem PUBLIC Eigen3::Eigen GSL::gsl tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES}
  Boost::iostreams Boost::system Boost::filesystem)
target_compile_definitions(adem PUBLIC ADEM_VERSION="${PROJECT_VERSION}")
target_compile_definitions(adem PRIVATE ADEM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(ADEM_OPENMP)
  target_link_libraries(adem PUBLIC OpenMP::OpenMP_CXX)
endif()

# The program: app/main.cpp hosts `verify`, so it alone links the verification suite.
add_executable(asphalt-dem app/main.cpp)
target_include_directories(asphalt-dem PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(asphalt-dem PRIVATE adem adem_verify)
