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
target_link_libraries(coning PUBLIC PkgConfig::GSL PkgConfig::CJSON m
  PRIVATE PkgConfig::YAML PkgConfig::PLPLOT PkgConfig::LAPACKE
          PkgConfig::OPENBLAS ${UDUNITS2_LIB} OpenMP::OpenMP_C Threads::Threads)
target_compile_definitions(coning PRIVATE CONING_VERSION="${PROJECT_VERSION}")
if(CONING_WITH_MPI AND MPI_C_FOUND)
  target_link_libraries(coning PRIVATE MPI::MPI_C)
  target_compile_definitions(coning PRIVATE CONING_HAVE_MPI=1)
endif()
set_target_properties(coning PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

file(GLOB CONING_CLI_SRC CONFIGURE_DEPENDS src/cli/*.c)
add_executable(coning_cli ${CONING_CLI_SRC})
set_target_properties(coning_cli PROPERTIES OUTPUT_NAME coning)
target_link_libraries(coning_cli PRIVATE coning)
target_include_directories(coning_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
if(CONING_WITH_MPI AND MPI_C_FOUND)
  target_link_libraries(coning_cli PRIVATE MPI::MPI_C)
  target_compile_definitions(coning_cli PRIVATE CONING_HAVE_MPI=1)
endif()

include(GNUInstallDirs)
# the installed command finds the installed library wherever the prefix is
# (cmake strips the build-tree run path on install)
set_target_properties(coning_cli PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS coning coning_cli EXPORT coningTargets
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
  target_link_libraries(${name} PRIVATE coning PkgConfig::LAPACKE
                        PkgConfig::PLPLOT)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                             ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    CONING_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    CONING_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    CONING_CLI="$<TARGET_FILE:coning_cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=2;OPENBLAS_NUM_THREADS=1")
endforeach()
# The allocation counter interposes malloc and pthread_mutex_lock for the
# shared libraries: its definitions must be in the dynamic symbol table.
set_target_properties(rhs_alloc_test PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(rhs_alloc_test PRIVATE ${CMAKE_DL_LIBS})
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

if(CONING_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

file(GLOB CONING_BENCH CONFIGURE_DEPENDS bench/*_bench.c)
foreach(src ${CONING_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE coning OpenMP::OpenMP_C)
  target_compile_definitions(${name} PRIVATE
    CONING_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
