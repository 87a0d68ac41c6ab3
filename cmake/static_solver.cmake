# Included by the top-level CMakeLists.txt after CHOLMOD_LIBRARY and CHOLMOD_INCLUDE_DIR are
# found; sets SLOSH_SOLVER_ARCHIVES (empty: link the shared libraries).
# The `slosh` executable links CHOLMOD and what it pulls in (AMD and its kin, LAPACK, BLAS and
# their Fortran, quad-precision and OpenMP runtimes) from their static archives: loading those
# eleven shared libraries was about 2 ms of every process, a tenth of a small `modes` run
# (docs/verification.md, 3.11). Only where every archive is there beside the shared libraries
# found (SuiteSparse's in CHOLMOD's folder, LAPACK's and BLAS's in the folder their shared
# alternatives resolve to, so the executable runs the same BLAS as the tests) and a program links
# with them; otherwise, and for the tests, the fuzzers and the Python module, the shared
# libraries. METIS (no archive in Debian) stays shared.
option(SLOSH_STATIC_SOLVER "Link the slosh executable's sparse solver statically where possible" ON)
set(SLOSH_SOLVER_ARCHIVES "")
if(SLOSH_STATIC_SOLVER AND NOT BUILD_SHARED_LIBS)
  set(archives_found TRUE)
  get_filename_component(cholmod_dir "${CHOLMOD_LIBRARY}" DIRECTORY)
  foreach(lib cholmod amd camd colamd ccolamd suitesparseconfig)
    find_library(SLOSH_STATIC_${lib} NAMES lib${lib}.a HINTS "${cholmod_dir}" NO_DEFAULT_PATH)
    if(NOT SLOSH_STATIC_${lib})
      set(archives_found FALSE)
    endif()
    list(APPEND SLOSH_SOLVER_ARCHIVES ${SLOSH_STATIC_${lib}})
  endforeach()
  find_library(SLOSH_METIS_SHARED NAMES metis libmetis.so.5)
  if(NOT SLOSH_METIS_SHARED)
    set(archives_found FALSE)
  endif()
  list(APPEND SLOSH_SOLVER_ARCHIVES ${SLOSH_METIS_SHARED})
  foreach(lib lapack blas)
    find_library(SLOSH_STATIC_${lib} NAMES lib${lib}.a)
    find_library(SLOSH_SHARED_${lib} NAMES lib${lib}.so.3 ${lib})
    get_filename_component(static_real "${SLOSH_STATIC_${lib}}" REALPATH)
    get_filename_component(shared_real "${SLOSH_SHARED_${lib}}" REALPATH)
    get_filename_component(static_dir "${static_real}" DIRECTORY)
    get_filename_component(shared_dir "${shared_real}" DIRECTORY)
    if(NOT SLOSH_STATIC_${lib} OR NOT SLOSH_SHARED_${lib} OR NOT static_dir STREQUAL shared_dir)
      set(archives_found FALSE)
    endif()
    list(APPEND SLOSH_SOLVER_ARCHIVES ${SLOSH_STATIC_${lib}})
  endforeach()
  foreach(lib gfortran quadmath gomp)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${lib}.a
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      set(archives_found FALSE)
    endif()
    list(APPEND SLOSH_SOLVER_ARCHIVES ${path})
  endforeach()
  find_package(Threads REQUIRED)
  list(APPEND SLOSH_SOLVER_ARCHIVES m Threads::Threads ${CMAKE_DL_LIBS})
  if(archives_found)
    # Found is not linkable: a program that reaches the supernodal factorization (BLAS, LAPACK)
    # must link with them.
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_INCLUDES ${CHOLMOD_INCLUDE_DIR})
    set(CMAKE_REQUIRED_LIBRARIES ${SLOSH_SOLVER_ARCHIVES})
    check_cxx_source_compiles("
      #include <cholmod.h>
      int main(int argc, char**) {
        cholmod_common c;
        cholmod_start(&c);
        if (argc > 99) cholmod_super_numeric(nullptr, nullptr, nullptr, nullptr, &c);
        return cholmod_finish(&c) ? 0 : 1;
      }" SLOSH_SOLVER_ARCHIVES_LINK)
    unset(CMAKE_REQUIRED_INCLUDES)
    unset(CMAKE_REQUIRED_LIBRARIES)
    if(NOT SLOSH_SOLVER_ARCHIVES_LINK)
      set(archives_found FALSE)
    endif()
  endif()
  if(archives_found)
    message(STATUS "slosh: the executable links CHOLMOD, LAPACK and BLAS statically")
  else()
    set(SLOSH_SOLVER_ARCHIVES "")
    message(STATUS "slosh: CHOLMOD's chain of static archives is incomplete or does not link: the executable links the shared libraries")
  endif()
endif()
