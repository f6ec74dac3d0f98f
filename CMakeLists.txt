cmake_minimum_required(VERSION 3.25)
project(asphalt_dem VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

# asphalt-dem: a clarity-first DEM reference implementation of visco-elastic
# asphalt mixtures after Cai, McDowell & Airey (2014). See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ADEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ADEM_OPENMP "Parallel force loops with OpenMP (results are thread-count independent)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(ADEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # LeakSanitizer's suppressions (one leak inside HDF5 on a damaged file; the file says why),
  # linked as an object into every program made from here on.
  add_library(adem_lsan_defaults OBJECT src/core/lsan_defaults.cpp)
  link_libraries(adem_lsan_defaults)
endif()

# The libraries of the project, found once here; the targets below only link them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GTest REQUIRED)
find_package(Boost REQUIRED COMPONENTS iostreams system filesystem)  # gnuplot-iostream needs it
find_path(GNUPLOT_IOSTREAM_INCLUDE_DIR gnuplot-iostream.h REQUIRED)
find_library(SUNDIALS_CVODE_LIB sundials_cvode REQUIRED)
find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial REQUIRED)
find_library(SUNDIALS_DENSE_LS_LIB sundials_sunlinsoldense REQUIRED)
find_library(SUNDIALS_DENSE_MAT_LIB sundials_sunmatrixdense REQUIRED)
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
# Scene files are TOML (toml++, header-only, Debian libtomlplusplus-dev): a
# maintained parser that reports line and column, instead of a hand-written one.
find_package(tomlplusplus REQUIRED)
# The command line is CLI11 (Debian libcli11-dev): subcommands with generated --help.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(ADEM_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

add_subdirectory(src)
add_subdirectory(verification)
enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)

# `cmake --install build [--prefix DIR]`: the program, and what `verify` and `paper` read
# (scenes, studies, teaching pages, the theory and the format documents, the Slurm script) under
# share/asphalt-dem, where the installed program finds them (src/app/main.cpp).
include(GNUInstallDirs)
install(TARGETS asphalt-dem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(ADEM_SHARE ${CMAKE_INSTALL_DATADIR}/asphalt-dem)
install(DIRECTORY verification/scenes verification/pages DESTINATION ${ADEM_SHARE}/verification)
install(DIRECTORY paper/scenes paper/studies DESTINATION ${ADEM_SHARE}/paper)
install(FILES paper/theory.md paper/equations.md paper/output-format.md paper/README.md
        DESTINATION ${ADEM_SHARE}/paper)
install(PROGRAMS paper/slurm/study_array.sh DESTINATION ${ADEM_SHARE}/paper/slurm)   # a study on a Slurm cluster
install(FILES README.md DESTINATION ${ADEM_SHARE})
