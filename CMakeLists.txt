cmake_minimum_required(VERSION 3.20)
project(slosh VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
# The test suite (GoogleTest). Off for the Python package's build (setup.py), which builds the
# module only.
option(SLOSH_TESTS "Build the test suite" ON)
if(SLOSH_TESTS)
  find_package(GTest REQUIRED)
endif()

# CHOLMOD from SuiteSparse (Debian ships headers under include/suitesparse).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# SuiteSparse_config (CHOLMOD's allocator hooks): tests/fem/test_cholmod_memory.cpp sets them.
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)

# The slosh executable's solver from static archives where possible (SLOSH_SOLVER_ARCHIVES).
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/static_solver.cmake)

option(SLOSH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SLOSH_SANITIZE)
  # -O1 (after the build type's -O3, so it wins): the instrumented -O3 build of a test file took
  # 6.6 times as long to compile (316 s against 48 s for tests/fem/test_propellant_matrices.cpp,
  # loaded machine), and -O1 is what the sanitizers' documentation recommends.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (python/, docs/python.md) links the libraries into a shared object, so they
# are then position-independent code (the executables are unchanged). Not in the sanitizer tree
# (an instrumented module needs the sanitizer runtime preloaded into python3). Debian's
# interpreter is preferred: python3-numpy and python3-pytest (scripts/setup.sh) are installed for
# it, not for another python3 earlier on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
include(CMakeDependentOption)
cmake_dependent_option(SLOSH_PYTHON "Build the slosh Python module (pybind11)" ON
  "pybind11_FOUND;NOT SLOSH_SANITIZE" OFF)
# setup.py asks for the module: without pybind11 the build stops here, saying what is missing.
option(SLOSH_REQUIRE_PYTHON "Fail when the Python module cannot be built" OFF)
if(SLOSH_REQUIRE_PYTHON AND NOT SLOSH_PYTHON)
  message(FATAL_ERROR "the slosh Python module needs pybind11 and Python's headers (Debian: "
    "pybind11-dev, python3-dev) and a build without SLOSH_SANITIZE")
endif()

set(slosh_warnings -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# mesh: contours, clipping, CGAL meshing, mesh I/O. The only user of CGAL.
add_library(slosh_mesh
  mesh/curve.cpp
  mesh/monotone_cubic.cpp
  mesh/contour.cpp
  mesh/liquid_region.cpp
  mesh/fill_volume.cpp
  mesh/meniscus_profile.cpp
  mesh/meniscus_wall.cpp
  mesh/meniscus.cpp
  mesh/meniscus_region.cpp
  mesh/size_field.cpp
  mesh/seed_rows.cpp
  mesh/mesher.cpp
  mesh/quadratic_nodes.cpp
  mesh/mesh_io.cpp
  mesh/vtu_writer.cpp
  mesh/version.cpp
  mesh/revolve.cpp)
target_include_directories(slosh_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(ZLIB REQUIRED)
target_link_libraries(slosh_mesh PRIVATE CGAL::CGAL ZLIB::ZLIB)
target_compile_options(slosh_mesh PRIVATE ${slosh_warnings})

# fem: elements, assembly, eigen-solution. Sees plain arrays only.
add_library(slosh_fem
  fem/quadrature.cpp
  fem/lagrange_triangle.cpp
  fem/function_space.cpp
  fem/assembly.cpp
  fem/condensed_factor.cpp
  fem/eigen_solver.cpp
  fem/analog.cpp
  fem/force_distribution.cpp
  fem/wall_problem.cpp
  fem/deflection_shape.cpp
  fem/propellant_matrices.cpp
  fem/beam.cpp
  fem/deformation_basis.cpp
  fem/coupled_vehicle.cpp
  fem/damping.cpp
  fem/slosh_problem.cpp
  fem/capillary_problem.cpp
  fem/version.cpp)
target_include_directories(slosh_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CHOLMOD_INCLUDE_DIR} ${SPECTRA_INCLUDE_DIR})
# A consumer with the property SLOSH_STATIC_SOLVER (the executable) gets the archives.
if(SLOSH_SOLVER_ARCHIVES)
  target_link_libraries(slosh_fem PUBLIC slosh_mesh Eigen3::Eigen
    "$<IF:$<BOOL:$<TARGET_PROPERTY:SLOSH_STATIC_SOLVER>>,${SLOSH_SOLVER_ARCHIVES},${CHOLMOD_LIBRARY}>")
else()
  target_link_libraries(slosh_fem PUBLIC slosh_mesh Eigen3::Eigen ${CHOLMOD_LIBRARY})
endif()
target_compile_options(slosh_fem PRIVATE ${slosh_warnings})

# verify: reference models, case files, the command line.
add_library(slosh_verify
  verify/legacy/bessel.cpp
  verify/legacy/cylinder_analog.cpp
  verify/legacy/cylinder_damping.cpp
  verify/legacy/damping_correlations.cpp
  verify/cases/units.cpp
  verify/cases/surface_tension.cpp
  verify/legacy/capillary_cylinder.cpp
  verify/legacy/capillary_annulus.cpp
  verify/cases/unit_system.cpp
  verify/cases/fill_level.cpp
  verify/cases/data_dir.cpp
  verify/cases/input_file.cpp
  verify/cases/toml_file.cpp
  verify/cases/nearest_name.cpp
  verify/cases/plain_text.cpp
  verify/output/quoting.cpp
  verify/output/meniscus_csv.cpp
  verify/output/gnuplot_drawing.cpp
  verify/cases/contour_file.cpp
  verify/tables/csv_table.cpp
  verify/tables/table_contour.cpp
  verify/commands/cases_command.cpp
  verify/legacy/equivalent_cylinder.cpp
  verify/legacy/bessel_series.cpp
  verify/legacy/lagrangian_method.cpp
  verify/tables/table_check.cpp
  verify/tables/damping_table_check.cpp
  verify/commands/check_table_command.cpp
  verify/analysis/sweep.cpp
  verify/analysis/fill_modes.cpp
  verify/analysis/mode_damping.cpp
  verify/analysis/capillary_analysis.cpp
  verify/analysis/meniscus_geometry.cpp
  verify/analysis/error_estimate.cpp
  verify/report/damping_section.cpp
  verify/analysis/sweep_table.cpp
  verify/commands/sweep_command.cpp
  verify/analysis/fill_selection.cpp
  verify/commands/order_check.cpp
  verify/commands/compare_command.cpp
  verify/analysis/comparison.cpp
  verify/analysis/tank_regions.cpp
  verify/tables/column_names.cpp
  verify/analysis/row_assessment.cpp
  verify/analysis/layers_analysis.cpp
  verify/commands/layers_command.cpp
  verify/analysis/lagrange_analysis.cpp
  verify/commands/lagrange_command.cpp
  verify/vehicle/vehicle_model.cpp
  verify/vehicle/vehicle_discretisation.cpp
  verify/commands/vehicle_command.cpp
  verify/vehicle/vehicle_flight.cpp
  verify/vehicle/vehicle_flight_tables.cpp
  verify/vehicle/vehicle_tables.cpp
  verify/vehicle/mode_tracking.cpp
  verify/commands/vehicle_setup.cpp
  verify/commands/vehicle_flight_command.cpp
  verify/report/report.cpp
  verify/report/report_verdict.cpp
  verify/report/report_signoff.cpp
  verify/report/report_assumptions.cpp
  verify/report/section_numbers.cpp
  verify/report/pdf_print.cpp
  verify/report/report_inputs.cpp
  verify/report/report_mode_shapes.cpp
  verify/report/report_sweeps.cpp
  verify/report/report_difference_figures.cpp
  verify/report/report_geometry_band.cpp
  verify/report/report_rows.cpp
  verify/report/report_higher_modes.cpp
  verify/report/report_low_gravity.cpp
  verify/report/report_convergence.cpp
  verify/report/report_validation.cpp
  verify/report/report_figures.cpp
  verify/report/lagrange_section.cpp
  verify/commands/report_command.cpp
  verify/commands/export_vtk_command.cpp
  verify/analysis/mode_fields.cpp
  verify/analysis/flight_profile.cpp
  verify/analysis/profile_table.cpp
  verify/commands/profile_command.cpp
  verify/cases/case_file.cpp
  verify/cases/tank_spec.cpp
  verify/output/case_toml.cpp
  verify/cases/vehicle_file.cpp
  verify/cases/shapes_file.cpp
  verify/output/atomic_file.cpp
  verify/export/nastran_cards.cpp
  verify/export/nastran_liquid.cpp
  verify/export/nastran_vehicle.cpp
  verify/export/nastran_units.cpp
  verify/export/nastran_dialect.cpp
  verify/output/temporaries.cpp
  verify/output/run_process.cpp
  verify/output/output_paths.cpp
  verify/output/report_folder.cpp
  verify/output/progress_line.cpp
  verify/output/figure_text.cpp
  verify/output/number_text.cpp
  verify/report/html_page.cpp
  verify/report/vehicle_report.cpp
  verify/report/vehicle_report_text.cpp
  verify/vehicle/vehicle_differences.cpp
  verify/commands/modes_command.cpp
  verify/commands/bench_command.cpp)
target_include_directories(slosh_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(slosh_verify PUBLIC slosh_fem Threads::Threads tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(slosh_verify PRIVATE ${slosh_warnings})
target_compile_definitions(slosh_verify PRIVATE SLOSH_REPORT_VERSION="${PROJECT_VERSION}")

# Installed data: the cases and the tables they read (relative paths kept), under the data
# folder; the binary finds it relative to itself (verify/cases/data_dir.cpp).
include(GNUInstallDirs)
file(RELATIVE_PATH slosh_data_relative "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/slosh")
set_source_files_properties(verify/cases/data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "SLOSH_DATA_RELATIVE=\"${slosh_data_relative}\"")

add_executable(slosh verify/commands/main.cpp)
target_link_libraries(slosh PRIVATE slosh_verify)
set_target_properties(slosh PROPERTIES SLOSH_STATIC_SOLVER ON)
target_compile_definitions(slosh PRIVATE SLOSH_VERSION="${PROJECT_VERSION}")

install(TARGETS slosh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY cases DESTINATION ${CMAKE_INSTALL_DATADIR}/slosh)
install(DIRECTORY tables DESTINATION ${CMAKE_INSTALL_DATADIR}/slosh)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Google Benchmark of the mesher's cost per triangle (issue 17), when libbenchmark-dev is there:
# cmake --build build --target bench_mesher && build/bench_mesher. Not built by default.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_mesher EXCLUDE_FROM_ALL bench/bench_mesher.cpp)
  target_link_libraries(bench_mesher PRIVATE slosh_mesh benchmark::benchmark)
endif()

# libFuzzer targets (clang only): cmake -DSLOSH_FUZZ=ON with CXX=clang++; see scripts/fuzz.sh.
option(SLOSH_FUZZ "Build the libFuzzer targets" OFF)
if(SLOSH_FUZZ)
  foreach(target case_file contour_file table_csv contour_mesh shapes_file vehicle_file profile_csv)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE slosh_verify)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(SLOSH_PYTHON)
  # The package slosh: its Python part (python/slosh/: argument checks, version) and its compiled
  # part slosh._slosh over slosh_verify, put together in build/python/slosh, so that
  # PYTHONPATH=build/python imports it as installed. Tested with pytest (tests/python/).
  set_target_properties(slosh_mesh slosh_fem slosh_verify PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(slosh_python_package ${CMAKE_BINARY_DIR}/python/slosh)
  pybind11_add_module(slosh_python MODULE python/slosh_module.cpp python/lagrange_binding.cpp
    python/vehicle_binding.cpp python/pickle_binding.cpp)
  set_target_properties(slosh_python PROPERTIES OUTPUT_NAME _slosh
    LIBRARY_OUTPUT_DIRECTORY ${slosh_python_package})
  target_link_libraries(slosh_python PRIVATE slosh_verify)
  target_compile_options(slosh_python PRIVATE ${slosh_warnings})
  target_compile_definitions(slosh_python PRIVATE SLOSH_VERSION="${PROJECT_VERSION}")
  # The module of the older layout (build/slosh.cpython-*.so, before the package) would shadow
  # the package for a python3 started in the build folder.
  file(GLOB slosh_stale_module ${CMAKE_BINARY_DIR}/slosh.cpython-*.so)
  if(slosh_stale_module)
    file(REMOVE ${slosh_stale_module})
  endif()
  file(GLOB slosh_python_files CONFIGURE_DEPENDS python/slosh/*.py)
  foreach(file ${slosh_python_files})
    get_filename_component(name ${file} NAME)
    configure_file(${file} ${slosh_python_package}/${name} COPYONLY)
  endforeach()
  # cmake --install: under the prefix's site-packages (lib/python3.X/site-packages, the
  # interpreter's own scheme for a prefix), or SLOSH_PYTHON_INSTALL_DIR (relative to the prefix).
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
    OUTPUT_VARIABLE slosh_site_packages OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(SLOSH_PYTHON_INSTALL_DIR ${slosh_site_packages} CACHE STRING
    "Where cmake --install puts the package slosh, relative to the prefix")
  install(TARGETS slosh_python LIBRARY DESTINATION ${SLOSH_PYTHON_INSTALL_DIR}/slosh)
  install(FILES ${slosh_python_files} DESTINATION ${SLOSH_PYTHON_INSTALL_DIR}/slosh)
endif()

if(SLOSH_TESTS)
enable_testing()
include(GoogleTest)
file(GLOB_RECURSE slosh_test_sources CONFIGURE_DEPENDS tests/*.cpp)
# tests/alloc replaces the global operator new: its own executable (below), not in slosh_tests.
list(FILTER slosh_test_sources EXCLUDE REGEX "/tests/alloc/")
add_executable(slosh_tests ${slosh_test_sources})
target_link_libraries(slosh_tests PRIVATE slosh_verify GTest::gtest_main ${SUITESPARSECONFIG_LIBRARY})
target_compile_definitions(slosh_tests PRIVATE SLOSH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SLOSH_BINARY="$<TARGET_FILE:slosh>")
add_dependencies(slosh_tests slosh)
gtest_discover_tests(slosh_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

if(SLOSH_PYTHON)
  # Run in the package's folder: python -m puts the working folder first on sys.path.
  add_test(NAME PythonModule
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/python
      --ignore=${CMAKE_CURRENT_SOURCE_DIR}/tests/python/test_install.py
      --ignore=${CMAKE_CURRENT_SOURCE_DIR}/tests/python/test_studies.py
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  set_tests_properties(PythonModule PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SLOSH_BINARY=$<TARGET_FILE:slosh>;SLOSH_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
  # The example studies (python/examples/tank_studies.py) serially, on a process pool and on a
  # Dask LocalCluster of two worker processes: two processes of their own, so the test
  # takes two of the suite's slots.
  add_test(NAME PythonStudies
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/python/test_studies.py
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  set_tests_properties(PythonStudies PROPERTIES TIMEOUT 900 PROCESSORS 2
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SLOSH_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
  # pip install into a fresh virtual environment (the module built again, from ccache when the
  # tree was built with it; else ~10 min on one core) and cmake --install into a prefix.
  add_test(NAME PythonInstall
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/python/test_install.py
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  set_tests_properties(PythonInstall PROPERTIES TIMEOUT 1800
    ENVIRONMENT "SLOSH_BUILD_DIR=${CMAKE_BINARY_DIR};SLOSH_BINARY=$<TARGET_FILE:slosh>;SLOSH_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
endif()
# Allocation failure at every point of a command line run in-process: verify/commands/main.cpp
# with its main() renamed, and a global operator new that throws at a chosen allocation. Not in
# the sanitizer tree: AddressSanitizer owns operator new, and LeakSanitizer reports what a child
# abandoned at its deliberate failure.
if(NOT SLOSH_SANITIZE)
add_executable(slosh_alloc_tests tests/alloc/test_allocation_failure.cpp verify/commands/main.cpp)
target_link_libraries(slosh_alloc_tests PRIVATE slosh_verify GTest::gtest_main)
# Symbol names in backtrace_symbols_fd (the failing allocation's call stack).
set_target_properties(slosh_alloc_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(slosh_alloc_tests PRIVATE main=slosh_main SLOSH_VERSION="${PROJECT_VERSION}"
  SLOSH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(slosh_alloc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
endif() # SLOSH_TESTS
