cmake_minimum_required(VERSION 3.18)
project(tcpchaos VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g")
set(CMAKE_C_FLAGS_RELEASE "-O3")
# Link-time optimisation for release builds: the event path crosses files (link -> node ->
# agent -> link); inlining across them is worth ~5%. No -ffast-math: results must not change.
include(CheckIPOSupported)
check_ipo_supported(RESULT TCPCHAOS_IPO OUTPUT ipo_msg LANGUAGES C)
if(TCPCHAOS_IPO AND CMAKE_BUILD_TYPE STREQUAL "Release")
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()

option(TCPCHAOS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# libFuzzer harnesses (tests/fuzz/fuzz_*.c, target fuzz_harnesses): a clang build, everything
# instrumented for coverage and built with ASan + UBSan. docs/reliability.md.
option(TCPCHAOS_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
if(TCPCHAOS_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TCPCHAOS_FUZZ needs clang: -DCMAKE_C_COMPILER=clang")
  endif()
  set(TCPCHAOS_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link -O1)
endif()

add_compile_options(-Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE)
if(TCPCHAOS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(DEPS REQUIRED IMPORTED_TARGET libconfig jansson gsl)
# Debian's libev-dev ships no .pc file: use pkg-config when it has one, else find it directly.
pkg_check_modules(LIBEV QUIET IMPORTED_TARGET libev)
if(LIBEV_FOUND)
  set(LIBEV_TARGET PkgConfig::LIBEV)
else()
  find_path(LIBEV_INCLUDE ev.h REQUIRED)
  find_library(LIBEV_LIBRARY ev REQUIRED)
  add_library(libev_imported INTERFACE)
  target_include_directories(libev_imported INTERFACE ${LIBEV_INCLUDE})
  target_link_libraries(libev_imported INTERFACE ${LIBEV_LIBRARY})
  set(LIBEV_TARGET libev_imported)
endif()
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
find_package(Threads REQUIRED)

# One library holds every subsystem; each directory is one layer of the data flow
# (core -> net -> tcp -> model/analysis -> cli). Sources are globbed so that adding a
# file to a layer needs no edit here.
# The layers below cli/ are compiled once, position-independent with hidden symbols, and go
# into both the static library (CLI, tests) and the shared libtcpchaos.so, which exports only
# the public API of include/tcpchaos.h (TC_API). Hidden symbols keep calls inside the
# library direct, so the CLI is as fast as with position-dependent code (bench/bench-ns2.sh).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS
  core/*.c net/*.c tcp/*.c engine/*.c model/*.c analysis/*.c ns2/*.c chaos/*.c api/*.c)
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.c)
list(FILTER CLI_SOURCES EXCLUDE REGEX ".*/cli/main\\.c$")
add_library(tcpchaos_obj OBJECT ${CORE_SOURCES})
set_target_properties(tcpchaos_obj PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden)
target_include_directories(tcpchaos_obj PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
target_link_libraries(tcpchaos_obj PUBLIC PkgConfig::DEPS ${LIBEV_TARGET} m)
add_library(tcpchaos_lib STATIC $<TARGET_OBJECTS:tcpchaos_obj> ${CLI_SOURCES})
target_include_directories(tcpchaos_lib PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
target_link_libraries(tcpchaos_lib PUBLIC PkgConfig::DEPS ${LIBEV_TARGET} m)
add_library(tcpchaos_shared SHARED $<TARGET_OBJECTS:tcpchaos_obj>)
set_target_properties(tcpchaos_shared PROPERTIES OUTPUT_NAME tcpchaos
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(tcpchaos_shared PRIVATE PkgConfig::DEPS ${LIBEV_TARGET} m)
configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/version.h @ONLY)

add_executable(tcpchaos cli/main.c)
target_link_libraries(tcpchaos PRIVATE tcpchaos_lib)

enable_testing()
# tests/test_*.c: one cmocka suite each.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.c)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tcpchaos_lib PkgConfig::CMOCKA)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  if(name STREQUAL "test_faults") # its own failing allocator (see the test)
    target_link_options(${name} PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc)
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "TCPCHAOS=$<TARGET_FILE:tcpchaos>;TCPCHAOS_SRC=${CMAKE_SOURCE_DIR}")
endforeach()
# tests/cli/*.sh and tests/ns2/*.sh: end-to-end checks of the command as a user runs it.
file(GLOB SH_TESTS CONFIGURE_DEPENDS tests/cli/*.sh tests/ns2/*.sh tests/ns2-1b5/*.sh)
foreach(sh ${SH_TESTS})
  get_filename_component(dir ${sh} DIRECTORY)
  get_filename_component(dir ${dir} NAME)
  get_filename_component(name ${sh} NAME_WE)
  add_test(NAME ${dir}_${name} COMMAND bash ${sh} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # exit 77: the test could not run (e.g. no ns-2): ctest reports it as skipped, not passed
  set_tests_properties(${dir}_${name} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT
    "TCPCHAOS=$<TARGET_FILE:tcpchaos>;TCPCHAOS_SRC=${CMAKE_SOURCE_DIR};TCPCHAOS_BUILD=${CMAKE_BINARY_DIR}")
endforeach()
# tests/fuzz/fuzz_*.c: one libFuzzer harness per reader, built by a TCPCHAOS_FUZZ (clang) build;
# every build registers a bounded run of each (tests/fuzz/run.sh H --runs N) against the
# harnesses of TCPCHAOS_FUZZ_BUILD, which ./run-tests builds; without them the tests skip (77).
set(TCPCHAOS_FUZZ_BUILD "${CMAKE_SOURCE_DIR}/build-fuzz" CACHE PATH "the TCPCHAOS_FUZZ build")
foreach(h scenario:1500 losses:20000 summary:20000 rundir:5000 ns2trace:20000 sweep:5000
          sweepstate:20000)
  string(REPLACE ":" ";" hn ${h})
  list(GET hn 0 hname)
  list(GET hn 1 hruns)
  add_test(NAME fuzz_${hname} COMMAND bash tests/fuzz/run.sh ${hname} --runs ${hruns}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz_${hname} PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "TCPCHAOS_FUZZ_BUILD=${TCPCHAOS_FUZZ_BUILD}")
endforeach()
if(TCPCHAOS_FUZZ)
  add_custom_target(fuzz_harnesses)
  file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/fuzz_*.c)
  list(FILTER FUZZ_SOURCES EXCLUDE REGEX ".*/fuzz_io\\.c$")
  foreach(src ${FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} tests/fuzz/fuzz_io.c)
    target_link_libraries(${name} PRIVATE tcpchaos_lib)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_harnesses ${name})
  endforeach()
endif()
# bench/bench_*.c: benchmarks, built but not registered as tests.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/bench_*.c)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tcpchaos_lib)
endforeach()

# Installation: the CLI, libtcpchaos.so (soname libtcpchaos.so.0), include/tcpchaos.h and
# tcpchaos.pc. tests/api/install.sh installs into a prefix inside the build directory and
# builds examples/ against it with pkg-config.
include(GNUInstallDirs)
install(TARGETS tcpchaos RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS tcpchaos_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/tcpchaos.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# relocatable: the prefix is found from the .pc file's own place (cmake --install --prefix P)
file(RELATIVE_PATH TCPCHAOS_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(tcpchaos.pc.in ${CMAKE_BINARY_DIR}/tcpchaos.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/tcpchaos.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# tests/api/*.c: programs on the public API, linked with the shared library as a user does.
file(GLOB API_TESTS CONFIGURE_DEPENDS tests/api/*.c)
foreach(src ${API_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(api_${name} ${src})
  target_include_directories(api_${name} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(api_${name} PRIVATE tcpchaos_shared Threads::Threads)
  add_test(NAME api_${name} COMMAND api_${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(api_${name} PROPERTIES ENVIRONMENT
    "TCPCHAOS=$<TARGET_FILE:tcpchaos>;TCPCHAOS_SRC=${CMAKE_SOURCE_DIR}")
endforeach()
set(TCPCHAOS_SAN_FLAGS "")
if(TCPCHAOS_SANITIZE)
  set(TCPCHAOS_SAN_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME api_install COMMAND bash ${CMAKE_SOURCE_DIR}/tests/api/install.sh
  ${CMAKE_BINARY_DIR} "${CMAKE_C_COMPILER}" "${TCPCHAOS_SAN_FLAGS}"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# python/: the cffi package's tests against this build's libtcpchaos.so and CLI.
set(TCPCHAOS_PY_MODE "")
if(TCPCHAOS_SANITIZE)
  set(TCPCHAOS_PY_MODE sanitized)
endif()
add_test(NAME python_pytest COMMAND bash ${CMAKE_SOURCE_DIR}/tests/python.sh ${TCPCHAOS_PY_MODE}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(python_pytest PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT
  "TCPCHAOS=$<TARGET_FILE:tcpchaos>;TCPCHAOS_SRC=${CMAKE_SOURCE_DIR};TCPCHAOS_LIB=$<TARGET_FILE:tcpchaos_shared>")
