cmake_minimum_required(VERSION 3.18)
project(coning VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g")

option(CONING_WITH_MPI "Build the MPI sweep driver" ON)
option(CONING_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(CONING_FUZZ "Build libFuzzer harnesses (clang)" OFF)
option(BUILD_SHARED_LIBS "Build libconing as a shared library" ON)

add_compile_options(-Wall -Wextra)
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
if(CONING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
find_library(UDUNITS2_LIB udunits2 REQUIRED)
find_path(UDUNITS2_INC udunits2.h PATH_SUFFIXES udunits2 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
if(CONING_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()

# Sources are globbed per layer (core, models, analysis, run; a folder per
# model family below them) so that a new model or analysis is one file
# (plus one registry line and one test).
file(GLOB_RECURSE CONING_LIB_SRC CONFIGURE_DEPENDS
     src/core/*.c src/models/*.c src/analysis/*.c src/run/*.c)
add_library(coning ${CONING_LIB_SRC})
# The stepper's stage and interpolation loops over the state vector: -O3
# vectorises them (measured: see src/core/dop853.c).
set_source_files_properties(src/core/dop853.c PROPERTIES COMPILE_OPTIONS -O3)
# The object files, for the layering test (tests/cli/layers.sh).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/coning_objects.txt
     CONTENT "$<JOIN:$<TARGET_OBJECTS:coning>,\n>\n")
target_include_directories(coning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${UDUNITS2_INC})
# PLplot and MPI are not linked into the core library (issue 13): plots
# go through libconing_plot, which coning_plot_write() opens on first use,
# and MPI through libconing_mpi, which the CLI opens under mpirun
# (src/core/plugin.c). `import coning` and `coning check` map neither.
target_link_libraries(coning PUBLIC PkgConfig::GSL PkgConfig::CJSON m
  PRIVATE PkgConfig::YAML PkgConfig::LAPACKE
          PkgConfig::OPENBLAS ${UDUNITS2_LIB} PkgConfig::NETCDF OpenMP::OpenMP_C Threads::Threads
          ${CMAKE_DL_LIBS})
target_compile_definitions(coning PRIVATE CONING_VERSION="${PROJECT_VERSION}")
set_target_properties(coning PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# libconing_plot: the one file that calls PLplot (always a shared library:
# it is opened by name, beside libconing)
add_library(coning_plot SHARED src/plot/plot.c)
target_include_directories(coning_plot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coning_plot PRIVATE coning PkgConfig::PLPLOT m)
set_target_properties(coning_plot PROPERTIES VERSION ${PROJECT_VERSION}
                      SOVERSION 0)
set(CONING_PLUGINS coning_plot)
# libconing_mpi: a sweep's ranks over MPI, for the CLI under mpirun
if(CONING_WITH_MPI AND MPI_C_FOUND)
  add_library(coning_mpi SHARED src/mpi/mpi.c)
  target_include_directories(coning_mpi PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(coning_mpi PRIVATE MPI::MPI_C)
  set_target_properties(coning_mpi PROPERTIES VERSION ${PROJECT_VERSION}
                        SOVERSION 0)
  list(APPEND CONING_PLUGINS coning_mpi)
endif()

file(GLOB CONING_CLI_SRC CONFIGURE_DEPENDS src/cli/*.c)
add_executable(coning_cli ${CONING_CLI_SRC})
set_target_properties(coning_cli PROPERTIES OUTPUT_NAME coning)
target_link_libraries(coning_cli PRIVATE coning)
# a Debug build under ASan runs the longest C tests (spinner_test) 5-10x
# slower than RelWithDebInfo
if(CONING_SANITIZE)
  set(CONING_TEST_TIMEOUT 900)
else()
  set(CONING_TEST_TIMEOUT 300)
endif()
if(CONING_SANITIZE)
  # LeakSanitizer's exit-time scan crashes (its tracer takes SIGSEGV) once
  # PLplot/cairo have been dlopen'ed mid-run; loaded at start, as before the
  # plugin split, the scan works, so sanitised CLIs link the plot library
  # (coning_plot_write's dlopen then finds it already loaded)
  target_link_libraries(coning_cli PRIVATE -Wl,--no-as-needed coning_plot
                        -Wl,--as-needed)
endif()
target_include_directories(coning_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# opened at run time, built with the command
add_dependencies(coning_cli ${CONING_PLUGINS})

include(GNUInstallDirs)
# the installed command finds the installed library wherever the prefix is
# (cmake strips the build-tree run path on install)
set_target_properties(coning_cli PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS coning coning_cli ${CONING_PLUGINS} EXPORT coningTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/coning DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
configure_file(cmake/coning.pc.in ${CMAKE_CURRENT_BINARY_DIR}/coning.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/coning.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- tests: every tests/*_test.c is one ctest -----------------------------
enable_testing()
file(GLOB CONING_TESTS CONFIGURE_DEPENDS tests/*_test.c)
foreach(src ${CONING_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE coning coning_plot PkgConfig::LAPACKE
                        PkgConfig::PLPLOT PkgConfig::NETCDF)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                             ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    CONING_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    CONING_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    CONING_CLI="$<TARGET_FILE:coning_cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${CONING_TEST_TIMEOUT}
    ENVIRONMENT "OMP_NUM_THREADS=2;OPENBLAS_NUM_THREADS=1")
endforeach()
# The allocation counter interposes malloc and pthread_mutex_lock for the
# shared libraries: its definitions must be in the dynamic symbol table.
set_target_properties(rhs_alloc_test PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(rhs_alloc_test PRIVATE ${CMAKE_DL_LIBS})
# tests/tools: helpers the shell tests call (nc_csv reads netCDF back
# through the C API)
add_executable(nc_csv tests/tools/nc_csv.c)
target_link_libraries(nc_csv PRIVATE PkgConfig::NETCDF m)
# Shell-level tests (CLI end to end): tests/cli/*.sh
file(GLOB CONING_SH_TESTS CONFIGURE_DEPENDS tests/cli/*.sh)
foreach(src ${CONING_SH_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME cli_${name} COMMAND sh ${src} $<TARGET_FILE:coning_cli>
           ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 300)
endforeach()
# the golden record runs every example deck (84 with the spinner's): ~2 min
# on an idle 2-core machine, over 300 s when it shares a loaded one
set_tests_properties(cli_golden_summaries PROPERTIES TIMEOUT 900)
# every example's outputs and reports (one headless Chromium): 2.5-4.8 min
# on the shared 2-core machine, over 300 s at load 7
set_tests_properties(cli_example_outputs PROPERTIES TIMEOUT 900)

if(CONING_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- the Python package (python/, issue 13) --------------------------------
# cffi in API mode, compiled against include/coning for Debian's
# /usr/bin/python3 (the python3 first on PATH may lack python3-cffi) into
# BUILD/python/coning; PYTHONPATH=BUILD/python imports it. Every
# python/tests/test_*.py is one ctest. Not with the sanitizers (the ASan
# runtime must come first in a process, and python3 is not built with it).
option(CONING_PYTHON "Build the Python package (python/)" ON)
set(CONING_PYTHON_EXE /usr/bin/python3 CACHE FILEPATH
    "Python that builds and tests the package (Debian's, with python3-cffi)")
if(CONING_PYTHON AND NOT CONING_SANITIZE AND NOT CONING_FUZZ
   AND BUILD_SHARED_LIBS)
  execute_process(COMMAND ${CONING_PYTHON_EXE} -c "import cffi, numpy, pandas"
                  RESULT_VARIABLE CONING_PY_RC OUTPUT_QUIET ERROR_QUIET)
  if(CONING_PY_RC EQUAL 0)
    file(GLOB CONING_PY_SRC CONFIGURE_DEPENDS python/coning/*.py)
    file(GLOB CONING_PUBLIC_H CONFIGURE_DEPENDS include/coning/*.h)
    set(CONING_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
    set(CONING_PY_STAMP ${CONING_PY_DIR}/coning/.built)
    add_custom_command(OUTPUT ${CONING_PY_STAMP}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CONING_PY_DIR}/coning
      COMMAND ${CMAKE_COMMAND} -E env
              CONING_INCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/include
              CONING_LIBRARY_DIR=$<TARGET_FILE_DIR:coning>
              ${CONING_PYTHON_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/python/coning_build.py
              ${CONING_PY_DIR} > ${CONING_PY_DIR}/build.log
      COMMAND ${CMAKE_COMMAND} -E copy ${CONING_PY_SRC} ${CONING_PY_DIR}/coning/
      COMMAND ${CMAKE_COMMAND} -E touch ${CONING_PY_STAMP}
      DEPENDS coning python/coning_build.py ${CONING_PY_SRC} ${CONING_PUBLIC_H}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
      COMMENT "Building the Python package (cffi) in ${CONING_PY_DIR}")
    add_custom_target(python ALL DEPENDS ${CONING_PY_STAMP})
    add_dependencies(python ${CONING_PLUGINS} coning_cli)
    file(GLOB CONING_PY_TESTS CONFIGURE_DEPENDS python/tests/test_*.py)
    foreach(src ${CONING_PY_TESTS})
      get_filename_component(name ${src} NAME_WE)
      add_test(NAME python_${name}
               COMMAND ${CONING_PYTHON_EXE} -m pytest -q -p no:cacheprovider
                       ${src}
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
      set_tests_properties(python_${name} PROPERTIES TIMEOUT 900
        ENVIRONMENT "PYTHONPATH=${CONING_PY_DIR};CONING_CLI=$<TARGET_FILE:coning_cli>;CONING_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR};OMP_NUM_THREADS=2;OPENBLAS_NUM_THREADS=1")
    endforeach()
  else()
    message(WARNING "coning: no Python package: ${CONING_PYTHON_EXE} lacks "
                    "cffi, numpy or pandas (scripts/install-deps.sh)")
  endif()
endif()

file(GLOB CONING_BENCH CONFIGURE_DEPENDS bench/*_bench.c)
foreach(src ${CONING_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE coning OpenMP::OpenMP_C)
  target_compile_definitions(${name} PRIVATE
    CONING_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
