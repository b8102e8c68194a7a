# The Python module gaittune (docs/python.md): pybind11 bindings of the libraries, built into
# <build>/python/gaittune*.so and installed beside the CLI into GAITTUNE_PYTHON_INSTALL_DIR under the prefix.
# No link-time optimisation (pybind11's default in Release): the libraries it links are built without it.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(gaittune_python MODULE gaittune_module.cpp)
set_target_properties(gaittune_python PROPERTIES OUTPUT_NAME gaittune LIBRARY_OUTPUT_DIRECTORY
                                                 ${CMAKE_BINARY_DIR}/python)
# The command line's input checks and its cycle scorer (header-only, src/cli/) are the module's too, and so are the
# build's code hash and version (a study the module writes is the command line's, resumable by either).
target_include_directories(gaittune_python PRIVATE ${CMAKE_SOURCE_DIR}/src/cli ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(gaittune_python PRIVATE GAITTUNE_VERSION="${PROJECT_VERSION}")
add_dependencies(gaittune_python code_hash)
target_compile_options(gaittune_python PRIVATE ${GAITTUNE_WARNINGS})
target_link_libraries(gaittune_python PRIVATE gaittune_lib CLI11::CLI11)

set(GAITTUNE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "where cmake --install puts the Python module, relative to the prefix")
install(TARGETS gaittune_python LIBRARY DESTINATION ${GAITTUNE_PYTHON_INSTALL_DIR} COMPONENT python)

# pytest over python/tests against the build tree's module and binary (ctest -R python).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE _py_test_deps
                OUTPUT_QUIET ERROR_QUIET)
if(_py_test_deps EQUAL 0)
  add_test(NAME python_bindings COMMAND ${Python3_EXECUTABLE} -m pytest -q -s -rs -p no:cacheprovider
                                        ${CMAKE_CURRENT_SOURCE_DIR}/tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(
    python_bindings
    PROPERTIES LABELS python TIMEOUT 120
               ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GAITTUNE_BIN=$<TARGET_FILE:gaittune>;GAITTUNE_SOURCE_DIR=${CMAKE_SOURCE_DIR};GAITTUNE_BUILD_DIR=${CMAKE_BINARY_DIR};GAITTUNE_PYTHON_INSTALL_DIR=${GAITTUNE_PYTHON_INSTALL_DIR}")
else()
  message(STATUS "gaittune: the Python tests need numpy and pytest for ${Python3_EXECUTABLE}: not registered")
endif()
