cmake_minimum_required(VERSION 3.22)
project(gaittune VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GAITTUNE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GAITTUNE_NATIVE "Optimise for AVX2/FMA CPUs (x86-64-v3); off: GCC 12 + Eigen 3.4 miscompiled our kinematics with it" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# assimp reads collision meshes for their bounding boxes (model/mesh_bounds.cpp); private to the model layer.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# TBB: the robustness analysis runs its independent bisections (and their seeds) as nested parallel tasks.
find_package(TBB REQUIRED)

# Bullet in double precision: the define must match the *-float64 libraries or memory is silently corrupted.
find_path(BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
foreach(lib BulletDynamics BulletCollision LinearMath BulletInverseDynamics BulletInverseDynamicsUtils)
  find_library(BULLET_${lib}_LIBRARY NAMES ${lib}-float64 REQUIRED)
endforeach()
add_library(bullet_float64 INTERFACE)
target_include_directories(bullet_float64 SYSTEM INTERFACE ${BULLET_INCLUDE_DIR})
target_compile_definitions(bullet_float64 INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(bullet_float64 INTERFACE ${BULLET_BulletDynamics_LIBRARY} ${BULLET_BulletCollision_LIBRARY}
                                               ${BULLET_LinearMath_LIBRARY})
add_library(bullet_inverse_dynamics INTERFACE)
target_link_libraries(bullet_inverse_dynamics INTERFACE bullet_float64 ${BULLET_BulletInverseDynamicsUtils_LIBRARY}
                                                        ${BULLET_BulletInverseDynamics_LIBRARY})

find_package(NLopt QUIET)
find_package(Ceres QUIET)
find_package(SQLiteCpp QUIET)

set(GAITTUNE_WARNINGS -Wall -Wextra)
set(GAITTUNE_OPT_FLAGS)
if(GAITTUNE_NATIVE AND NOT GAITTUNE_SANITIZE)
  list(APPEND GAITTUNE_OPT_FLAGS -march=x86-64-v3)
endif()
if(GAITTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers, each a static library that only links the layers below it (see ../shared/design.md).
function(gaittune_layer name)
  set(srcs)
  foreach(dir ${ARGN})
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE ${GAITTUNE_WARNINGS} ${GAITTUNE_OPT_FLAGS})
  target_compile_options(${name} PUBLIC ${GAITTUNE_OPT_FLAGS})
endfunction()

gaittune_layer(gaittune_dynamics common spatial model dynamics)
target_link_libraries(gaittune_dynamics PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM PkgConfig::ASSIMP)

gaittune_layer(gaittune_io io)
target_link_libraries(gaittune_io PUBLIC gaittune_dynamics nlohmann_json::nlohmann_json yaml-cpp)

set(GAITTUNE_LIBS gaittune_dynamics gaittune_io)
file(GLOB_RECURSE _sim_srcs CONFIGURE_DEPENDS src/sim/*.cpp)
if(_sim_srcs)
  gaittune_layer(gaittune_sim sim)
  target_link_libraries(gaittune_sim PUBLIC gaittune_dynamics gaittune_io bullet_float64 yaml-cpp)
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
  target_link_libraries(gaittune_cycle PUBLIC ${GAITTUNE_LIBS} Ceres::ceres)
  list(APPEND GAITTUNE_LIBS gaittune_cycle)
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

# GAITTUNE_CODE_HASH (generated/code_hash.hpp) on every build: the study store refuses to resume other code's study.
add_custom_target(code_hash
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/code_hash.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/code_hash.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/code_hash.hpp
  COMMENT "code hash")

file(GLOB_RECURSE cli_srcs CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(gaittune ${cli_srcs})
add_dependencies(gaittune code_hash)
target_include_directories(gaittune PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_options(gaittune PRIVATE ${GAITTUNE_WARNINGS})
target_compile_definitions(gaittune PRIVATE GAITTUNE_VERSION="${PROJECT_VERSION}"
                                            GAITTUNE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(gaittune PRIVATE gaittune_lib CLI11::CLI11)
if(GAITTUNE_HAVE_MPI)
  target_link_libraries(gaittune PRIVATE gaittune_mpi)
  target_compile_definitions(gaittune PRIVATE GAITTUNE_HAVE_MPI=1)
endif()
if(TARGET bullet_inverse_dynamics)
  target_link_libraries(gaittune PRIVATE benchmark::benchmark)
endif()
set_target_properties(gaittune PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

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
      target_compile_definitions(test_${layer} PRIVATE GAITTUNE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                       GAITTUNE_BINARY="$<TARGET_FILE:gaittune>")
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

# kill -9 at 5 seeded random moments of a small tune, resumed each time: the final best.yaml must be bit-identical.
add_test(NAME kill9_resume COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/kill9_resume.sh --bin $<TARGET_FILE:gaittune>
                                   --trials 5 --seed 1)
set_tests_properties(kill9_resume PROPERTIES TIMEOUT 180)

file(GLOB bench_srcs CONFIGURE_DEPENDS bench/*.cpp)
if(bench_srcs)
  add_executable(gaittune_bench ${bench_srcs})
  target_compile_options(gaittune_bench PRIVATE ${GAITTUNE_WARNINGS})
  target_compile_definitions(gaittune_bench PRIVATE GAITTUNE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(gaittune_bench PRIVATE gaittune_lib benchmark::benchmark)
endif()

# The MPI run farm against the single-process run: bit-identical on 2 ranks, a rank killed on 3 and resumed on 2.
if(GAITTUNE_HAVE_MPI)
  add_test(NAME mpi_identity COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/mpi_identity.sh --bin $<TARGET_FILE:gaittune>
                                     --mpirun ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_identity PROPERTIES TIMEOUT 120)
endif()
