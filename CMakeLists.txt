cmake_minimum_required(VERSION 3.22)
project(gaittune VERSION 1.0.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GAITTUNE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GAITTUNE_NATIVE "Optimise for AVX2/FMA CPUs (-march=x86-64-v3): 4-17 % faster, not portable, other bits (docs/dynamics.md)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# assimp reads collision meshes for their bounding boxes (model/mesh_bounds.cpp); private to the model layer.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
# TinyXML (urdfdom's own XML parser, Debian's libtinyxml-dev) reads SRDF poses for robot init (sim/srdf.cpp).
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# TBB: the robustness analysis runs its independent bisections (and their seeds) as nested parallel tasks.
find_package(TBB REQUIRED)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Bullet in double precision (gaittune::bullet_float64); the installed package defines it the same way.
include(${CMAKE_SOURCE_DIR}/cmake/gaittuneBullet.cmake)
if(NOT gaittune_BULLET_FOUND)
  message(FATAL_ERROR "Bullet in double precision not found (Debian: libbullet-dev, libbullet-extras-dev)")
endif()
foreach(lib BulletInverseDynamics BulletInverseDynamicsUtils)
  find_library(BULLET_${lib}_LIBRARY NAMES ${lib}-float64 REQUIRED)
endforeach()
add_library(bullet_inverse_dynamics INTERFACE)
target_link_libraries(bullet_inverse_dynamics INTERFACE gaittune::bullet_float64 ${BULLET_BulletInverseDynamicsUtils_LIBRARY}
                                                        ${BULLET_BulletInverseDynamics_LIBRARY})

find_package(NLopt QUIET)
find_package(Ceres QUIET)
find_package(SQLiteCpp QUIET)

set(GAITTUNE_WARNINGS -Wall -Wextra)
set(GAITTUNE_OPT_FLAGS)
if(GAITTUNE_NATIVE)
  list(APPEND GAITTUNE_OPT_FLAGS -march=x86-64-v3)
endif()
option(GAITTUNE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh)" OFF)
if(GAITTUNE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GAITTUNE_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  # Coverage instrumentation and the sanitizers on everything the targets reach; -fsanitize=fuzzer at link.
  # -g1: line tables only, all a sanitizer's stack trace needs; full debug info makes the objects several times
  # larger, and CI machines can be short of disk.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GAITTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers, each a static library that only links the layers below it (CONTRIBUTING.md). Installed and exported
# as gaittune::<layer> (gaittune::dynamics, ...); the same names work inside this build as aliases.
function(gaittune_layer name)
  set(srcs)
  foreach(dir ${ARGN})
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  add_library(${name} STATIC ${srcs})
  string(REPLACE "gaittune_" "" short ${name})
  add_library(gaittune::${short} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # the public headers use C++20 (std::span, concepts): a consumer gets the standard with the target
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_compile_options(${name} PRIVATE ${GAITTUNE_WARNINGS} ${GAITTUNE_OPT_FLAGS})
  target_compile_options(${name} PUBLIC ${GAITTUNE_OPT_FLAGS})
  if(GAITTUNE_SANITIZE)
    # a consumer of the installed sanitized libraries needs the sanitizer runtimes at its link
    target_link_options(${name} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

gaittune_layer(gaittune_dynamics common spatial model dynamics)
target_link_libraries(gaittune_dynamics PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::ASSIMP)

gaittune_layer(gaittune_io io)
target_link_libraries(gaittune_io PUBLIC gaittune_dynamics nlohmann_json::nlohmann_json yaml-cpp)

set(GAITTUNE_LIBS gaittune_dynamics gaittune_io)
file(GLOB_RECURSE _sim_srcs CONFIGURE_DEPENDS src/sim/*.cpp)
if(_sim_srcs)
  gaittune_layer(gaittune_sim sim)
  target_link_libraries(gaittune_sim PUBLIC gaittune_dynamics gaittune_io gaittune::bullet_float64 yaml-cpp
                                     PRIVATE PkgConfig::TINYXML)
  list(APPEND GAITTUNE_LIBS gaittune_sim)
endif()
file(GLOB_RECURSE _control_srcs CONFIGURE_DEPENDS src/control/*.cpp)
if(_control_srcs)
  gaittune_layer(gaittune_control control)
  target_link_libraries(gaittune_control PUBLIC gaittune_dynamics gaittune_io yaml-cpp)
  list(APPEND GAITTUNE_LIBS gaittune_control)
endif()
file(GLOB_RECURSE _tune_srcs CONFIGURE_DEPENDS src/tune/*.cpp)
if(_tune_srcs)
  gaittune_layer(gaittune_tune tune)
  target_link_libraries(gaittune_tune PUBLIC ${GAITTUNE_LIBS} NLopt::nlopt SQLiteCpp yaml-cpp nlohmann_json::nlohmann_json Threads::Threads
                                      TBB::tbb)
  list(APPEND GAITTUNE_LIBS gaittune_tune)
endif()
file(GLOB_RECURSE _cycle_srcs CONFIGURE_DEPENDS src/cycle/*.cpp)
if(_cycle_srcs)
  gaittune_layer(gaittune_cycle cycle)
  target_link_libraries(gaittune_cycle PUBLIC ${GAITTUNE_LIBS} Ceres::ceres TBB::tbb)
  list(APPEND GAITTUNE_LIBS gaittune_cycle)
endif()

# The browser report (report.hpp): above tune and cycle, it reads what they write. Its page is share/report/
# (HTML and JavaScript), embedded at build time; three.js is Debian's libjs-three, read where
# GAITTUNE_THREEJS_DIR says when a report is written (the environment variable of that name overrides it).
set(GAITTUNE_THREEJS_DIR "/usr/share/javascript/three" CACHE PATH
    "three.js (Debian libjs-three: three.min.js, examples/js/controls/OrbitControls.js) inlined into report.html")
file(GLOB_RECURSE _report_srcs CONFIGURE_DEPENDS src/report/*.cpp)
if(_report_srcs)
  set(_report_assets ${CMAKE_SOURCE_DIR}/share/report/report.html ${CMAKE_SOURCE_DIR}/share/report/report.js)
  set(_report_gen ${CMAKE_BINARY_DIR}/generated/report_assets.cpp)
  add_custom_command(
    OUTPUT ${_report_gen}
    COMMAND ${CMAKE_COMMAND} -DNAMES=kReportTemplate,kReportJs
            -DFILES=${CMAKE_SOURCE_DIR}/share/report/report.html,${CMAKE_SOURCE_DIR}/share/report/report.js
            -DNS=gaittune::report -DOUT=${_report_gen} -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${_report_assets} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "embedding the report page")
  gaittune_layer(gaittune_report report)
  target_sources(gaittune_report PRIVATE ${_report_gen})
  target_include_directories(gaittune_report PRIVATE ${CMAKE_SOURCE_DIR}/src/report)
  target_compile_definitions(gaittune_report PRIVATE GAITTUNE_THREEJS_DIR="${GAITTUNE_THREEJS_DIR}")
  target_link_libraries(gaittune_report PUBLIC ${GAITTUNE_LIBS} nlohmann_json::nlohmann_json)
  list(APPEND GAITTUNE_LIBS gaittune_report)
endif()

# Open MPI scale-out of `gaittune tune` (src/mpi/, docs/throughput.md): AUTO builds it when MPI is found, ON
# requires it, OFF leaves it out. Only the binary links it: the libraries and their tests are the same either way.
set(GAITTUNE_MPI AUTO CACHE STRING "Build the MPI run farm of gaittune tune: AUTO (if MPI is found), ON, OFF")
set_property(CACHE GAITTUNE_MPI PROPERTY STRINGS AUTO ON OFF)
string(TOUPPER "${GAITTUNE_MPI}" _mpi_mode)
set(GAITTUNE_HAVE_MPI OFF)
if(_mpi_mode STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(GAITTUNE_HAVE_MPI ON)
elseif(_mpi_mode STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
  set(GAITTUNE_HAVE_MPI ${MPI_CXX_FOUND})
elseif(NOT _mpi_mode STREQUAL "OFF")
  message(FATAL_ERROR "GAITTUNE_MPI: AUTO, ON or OFF, not ${GAITTUNE_MPI}")
endif()
if(GAITTUNE_HAVE_MPI AND TARGET gaittune_tune)
  gaittune_layer(gaittune_mpi mpi)
  target_link_libraries(gaittune_mpi PUBLIC gaittune_tune PRIVATE MPI::MPI_CXX)
  message(STATUS "gaittune: MPI run farm on (${MPIEXEC_EXECUTABLE})")
else()
  set(GAITTUNE_HAVE_MPI OFF)
  message(STATUS "gaittune: MPI run farm off (GAITTUNE_MPI=${GAITTUNE_MPI})")
endif()

# One umbrella library the tests, benchmarks and the binary link.
add_library(gaittune_lib INTERFACE)
target_link_libraries(gaittune_lib INTERFACE ${GAITTUNE_LIBS} yaml-cpp nlohmann_json::nlohmann_json)

# GAITTUNE_SOURCE_DIR and GAITTUNE_BINARY for the build-tree programs (cmake/build_paths.hpp says why functions).
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/generated/build_paths.cpp
     CONTENT "extern \"C\" const char* gaittune_source_dir() { return \"${CMAKE_SOURCE_DIR}\"; }
extern \"C\" const char* gaittune_binary_path() { return \"$<TARGET_FILE:gaittune>\"; }
")
add_library(gaittune_build_paths STATIC ${CMAKE_BINARY_DIR}/generated/build_paths.cpp)
target_compile_options(gaittune_build_paths INTERFACE -include ${CMAKE_SOURCE_DIR}/cmake/build_paths.hpp)

# GAITTUNE_CODE_HASH (generated/code_hash.hpp) on every build: the study store refuses to resume other code's study.
# The build's flavour is part of it: -march=x86-64-v3 lets the compiler fuse multiply-adds (FMA), which changes the
# last bits of every trajectory, so a native build's evaluations are not an SSE2 build's.
string(JOIN " " GAITTUNE_BUILD_FLAVOUR ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}
       ${GAITTUNE_OPT_FLAGS} sanitize=${GAITTUNE_SANITIZE})
add_custom_target(code_hash
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/code_hash.hpp
          "-DFLAVOUR=${GAITTUNE_BUILD_FLAVOUR}" -P ${CMAKE_SOURCE_DIR}/cmake/code_hash.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/code_hash.hpp
  COMMENT "code hash"
  VERBATIM)

file(GLOB_RECURSE cli_srcs CONFIGURE_DEPENDS src/cli/*.cpp)
# `problem init` writes the default 3.6 m/s problems and the command envelope made for any robot: their text (and
# the steering trot the envelope starts from) is embedded, one home for them.
set(_templates_gen ${CMAKE_BINARY_DIR}/generated/problem_templates.cpp)
add_custom_command(
  OUTPUT ${_templates_gen}
  COMMAND ${CMAKE_COMMAND} -DNAMES=kTrotTemplate,kTrotHipTemplate,kEnvelopeTemplate,kSteerParams
          -DFILES=${CMAKE_SOURCE_DIR}/problems/trot-3.6.yaml,${CMAKE_SOURCE_DIR}/problems/trot-3.6-hip.yaml,${CMAKE_SOURCE_DIR}/problems/envelope.yaml,${CMAKE_SOURCE_DIR}/problems/params/steer.yaml
          -DNS=gaittune::cli -DOUT=${_templates_gen} -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/problems/trot-3.6.yaml ${CMAKE_SOURCE_DIR}/problems/trot-3.6-hip.yaml
          ${CMAKE_SOURCE_DIR}/problems/envelope.yaml ${CMAKE_SOURCE_DIR}/problems/params/steer.yaml
          ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "embedding the problem templates")
add_executable(gaittune ${cli_srcs} ${_templates_gen})
add_dependencies(gaittune code_hash)
target_include_directories(gaittune PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_options(gaittune PRIVATE ${GAITTUNE_WARNINGS})
# An installed gaittune finds its models from its own location (bin/../share/gaittune); the build-tree binary,
# which has no such folder beside it, uses the source tree.
set(GAITTUNE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/gaittune)
file(RELATIVE_PATH GAITTUNE_DATA_FROM_BINDIR /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${GAITTUNE_INSTALL_DATADIR})
target_compile_definitions(gaittune PRIVATE GAITTUNE_VERSION="${PROJECT_VERSION}"
                                            GAITTUNE_DATA_FROM_BINDIR="${GAITTUNE_DATA_FROM_BINDIR}")
target_link_libraries(gaittune PRIVATE gaittune_lib gaittune_build_paths CLI11::CLI11)
if(GAITTUNE_HAVE_MPI)
  target_link_libraries(gaittune PRIVATE gaittune_mpi)
  target_compile_definitions(gaittune PRIVATE GAITTUNE_HAVE_MPI=1)
endif()
if(TARGET bullet_inverse_dynamics)
  target_link_libraries(gaittune PRIVATE benchmark::benchmark)
endif()
set_target_properties(gaittune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# cmake --install build --prefix P: the binary, the layers' static libraries and headers, the CMake package
# (find_package(gaittune) -> gaittune::dynamics ...), gaittune.pc (the dynamics layer), and the data the binary
# and a new user need (models, problem templates with their parameter files, docs) under P/share/gaittune.
install(TARGETS gaittune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${GAITTUNE_LIBS} EXPORT gaittuneTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gaittune DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(GAITTUNE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaittune)
install(EXPORT gaittuneTargets NAMESPACE gaittune:: DESTINATION ${GAITTUNE_CMAKE_DIR})
configure_package_config_file(cmake/gaittuneConfig.cmake.in ${CMAKE_BINARY_DIR}/gaittuneConfig.cmake
                              INSTALL_DESTINATION ${GAITTUNE_CMAKE_DIR} PATH_VARS GAITTUNE_INSTALL_DATADIR)
# 0.x: a minor version may change the API
write_basic_package_version_file(${CMAKE_BINARY_DIR}/gaittuneConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/gaittuneConfig.cmake ${CMAKE_BINARY_DIR}/gaittuneConfigVersion.cmake
              cmake/gaittuneBullet.cmake DESTINATION ${GAITTUNE_CMAKE_DIR})
file(RELATIVE_PATH GAITTUNE_PC_PREFIX_FROM_PCDIR /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/gaittune.pc.in ${CMAKE_BINARY_DIR}/gaittune.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/gaittune.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY models problems docs DESTINATION ${GAITTUNE_INSTALL_DATADIR} PATTERN test EXCLUDE)
install(FILES README.md DESTINATION ${GAITTUNE_INSTALL_DATADIR})

enable_testing()
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)
# One test executable per source layer: tests mirror the source tree.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(layer ${dir} NAME)
    file(GLOB_RECURSE tsrcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(tsrcs)
      add_executable(test_${layer} ${tsrcs})
      target_compile_options(test_${layer} PRIVATE ${GAITTUNE_WARNINGS})
      target_include_directories(test_${layer} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
      target_link_libraries(test_${layer} PRIVATE gaittune_build_paths)
      if(layer STREQUAL "model" OR layer STREQUAL "dynamics" OR layer STREQUAL "spatial")
        # the lower layers' tests link only those layers (quick sanitizer builds)
        target_link_libraries(test_${layer} PRIVATE gaittune_dynamics yaml-cpp bullet_inverse_dynamics GTest::gtest_main
                                                    GTest::gmock)
      else()
        target_link_libraries(test_${layer} PRIVATE gaittune_lib bullet_inverse_dynamics GTest::gtest_main GTest::gmock)
        add_dependencies(test_${layer} gaittune)  # CLI tests run the binary
      endif()
      gtest_discover_tests(test_${layer} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# The code hash changes with the build flavour (tests/cmake/code_hash_flavour.cmake).
add_test(NAME code_hash_flavour COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
                                        -DWORK=${CMAKE_BINARY_DIR}/code_hash_flavour
                                        -P ${CMAKE_SOURCE_DIR}/tests/cmake/code_hash_flavour.cmake)

# kill -9 at 20 seeded random moments of a small tune, resumed each time: the final best.yaml must be bit-identical.
# The same for a two-stage gain schedule and for a tune that scores the limit cycle (Ceres inside the evaluation).
add_test(NAME kill9_resume COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/kill9_resume.sh --bin $<TARGET_FILE:gaittune>
                                   --trials 20 --seed 1)
add_test(NAME kill9_resume_schedule COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/kill9_resume.sh
                                            --bin $<TARGET_FILE:gaittune> --kind schedule --evaluations 12 --trials 20 --seed 2)
add_test(NAME kill9_resume_cycle COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/kill9_resume.sh
                                         --bin $<TARGET_FILE:gaittune> --kind cycle --evaluations 5 --trials 20 --seed 3)
set_tests_properties(kill9_resume kill9_resume_schedule kill9_resume_cycle PROPERTIES TIMEOUT 300)
# COST: the seconds each took on a 2-core machine, so that ctest -j starts the long script tests first (a fresh
# build has no timing history, and the longest one started last would run alone at the end).
set_tests_properties(kill9_resume PROPERTIES COST 13)
set_tests_properties(kill9_resume_schedule PROPERTIES COST 12)
set_tests_properties(kill9_resume_cycle PROPERTIES COST 29)

# Test robots of every convention through the whole pipeline, init to replays (scripts/robot_pipeline.sh --quick:
# three evaluations per stage, so it checks the verbs work together on each, not how well the robot trots).
foreach(robot calf_end hydraulic offset_foot symmetric_knees tiny_mesh)
  set(srdf)
  if(EXISTS ${CMAKE_SOURCE_DIR}/models/test/${robot}.srdf)
    set(srdf -- --srdf ${CMAKE_SOURCE_DIR}/models/test/${robot}.srdf)
  endif()
  add_test(NAME robot_pipeline_${robot} COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/robot_pipeline.sh
                                                ${CMAKE_SOURCE_DIR}/models/test/${robot}.urdf --quick --bin $<TARGET_FILE:gaittune>
                                                --work ${CMAKE_BINARY_DIR}/robot_pipeline/${robot} ${srdf})
  set_tests_properties(robot_pipeline_${robot} PROPERTIES TIMEOUT 300 COST 25)
endforeach()

# scripts/compare_algorithms.sh on the tiny problem, two algorithms: its table checked against the study stores.
add_test(NAME compare_algorithms COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/compare_algorithms.sh
                                         --bin $<TARGET_FILE:gaittune> --problem ${CMAKE_SOURCE_DIR}/problems/tiny.yaml
                                         --evaluations 6 --algorithms "LN_SBPLX GN_CRS2_LM" --threads 1 --check)
set_tests_properties(compare_algorithms PROPERTIES TIMEOUT 120)

# Fuzz targets (fuzz/*_fuzz.cpp, fuzz/fuzz_target.hpp): libFuzzer programs with GAITTUNE_FUZZ, else replay
# programs that ctest runs over each target's seed corpus (the project's own input files, the bad-input corpus and
# the inputs fuzzing found, fuzz/regressions/<target>/).
set(fuzz_corpus_params problems/params tests/cli/bad_input/params)
set(fuzz_corpus_urdf models tests/model/data tests/cli/bad_input/urdf)
set(fuzz_corpus_state tests/cli/bad_input/state)
set(fuzz_corpus_problem problems tests/cli/bad_input/problem)
# Each target links only the layer it reads with (a fuzz build then compiles only what it fuzzes).
set(fuzz_libs_params gaittune_control)
set(fuzz_libs_urdf gaittune_dynamics)
set(fuzz_libs_state gaittune_io)
set(fuzz_libs_problem gaittune_tune)
file(GLOB fuzz_srcs CONFIGURE_DEPENDS fuzz/*_fuzz.cpp)
foreach(src ${fuzz_srcs})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "_fuzz" "" kind ${name})
  if(GAITTUNE_FUZZ)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    set(name ${name}_replay)
    add_executable(${name} ${src} fuzz/replay_main.cpp)
    set(corpus)
    foreach(d ${fuzz_corpus_${kind}})
      list(APPEND corpus ${CMAKE_SOURCE_DIR}/${d})
    endforeach()
    if(EXISTS ${CMAKE_SOURCE_DIR}/fuzz/regressions/${kind})
      list(APPEND corpus ${CMAKE_SOURCE_DIR}/fuzz/regressions/${kind})
    endif()
    add_test(NAME fuzz_corpus_${kind} COMMAND ${name} ${corpus})
  endif()
  target_compile_options(${name} PRIVATE ${GAITTUNE_WARNINGS})
  target_link_libraries(${name} PRIVATE ${fuzz_libs_${kind}} gaittune_build_paths)
endforeach()

# Installs this build into a fresh temporary prefix, builds examples/table2 against it with find_package and runs
# it, and runs the installed gaittune on a copied problem from another folder.
add_test(NAME install_consumer COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/install_check.sh --build ${CMAKE_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300 COST 11)

# The docs point to docs/results.md by section: every such link has its section; no tracker numbers anywhere.
add_test(NAME docs COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check_docs.sh)
# CONTRIBUTING.md's layer rule: each layer includes only the layers below it; Bullet only in sim, <mpi.h> in mpi.
add_test(NAME layers COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/layer_check.sh)

file(GLOB bench_srcs CONFIGURE_DEPENDS bench/*.cpp)
if(bench_srcs)
  add_executable(gaittune_bench ${bench_srcs})
  target_compile_options(gaittune_bench PRIVATE ${GAITTUNE_WARNINGS})
  target_link_libraries(gaittune_bench PRIVATE gaittune_lib gaittune_build_paths benchmark::benchmark)
endif()

# The MPI run farm against the single-process run: bit-identical on 2 ranks, two searches on groups of ranks, a rank
# killed on 3 and resumed on 2.
if(GAITTUNE_HAVE_MPI)
  add_test(NAME mpi_identity COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/mpi_identity.sh --bin $<TARGET_FILE:gaittune>
                                     --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_identity PROPERTIES TIMEOUT 240 COST 64)
endif()

# The Python module (python/, docs/python.md): on by default when pybind11 and Python 3 (with its headers) are
# found. The interpreter: Python3_EXECUTABLE if given, else the first python3 (PATH, then /usr/bin) that has NumPy.
if(NOT Python3_EXECUTABLE)
  find_program(_gaittune_path_python3 NAMES python3 NO_CACHE)
  foreach(_py ${_gaittune_path_python3} /usr/bin/python3)
    if(EXISTS ${_py})
      execute_process(COMMAND ${_py} -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE ${_py} CACHE FILEPATH "Python 3 interpreter of the gaittune module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
set(_gaittune_python_default OFF)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(_gaittune_python_default ON)
  endif()
endif()
option(GAITTUNE_PYTHON "Build the Python module gaittune (pybind11; docs/python.md)" ${_gaittune_python_default})
if(GAITTUNE_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "GAITTUNE_PYTHON needs Python 3 with its headers and pybind11 (Debian: python3-dev, "
                        "pybind11-dev)")
  endif()
  add_subdirectory(python)
  message(STATUS "gaittune: Python module on (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
else()
  message(STATUS "gaittune: Python module off (needs pybind11 and Python 3 headers; Debian: pybind11-dev, python3-dev)")
endif()
