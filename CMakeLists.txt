cmake_minimum_required(VERSION 3.25)
project(virial VERSION 0.1.0 LANGUAGES C CXX)

# Release with debug info unless told otherwise (docs/interface.md §1).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# -O2 -g is CMake's RelWithDebInfo default; we want -O3.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG")

# Like SWIFT and GADGET builds, optimise for the CPU we build on (AVX-512 /
# AVX2 + FMA where present: 10-30 % on the Evrard run). Results then agree
# between machines to round-off, not bit for bit (restarts on one machine stay
# bit-identical). Turn off for a binary that must run on older CPUs: the
# gravity sums still pick AVX-512/AVX2 at run time (core/simd_clones.hpp).
option(VIRIAL_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
if(VIRIAL_NATIVE)
  add_compile_options(-march=native)
endif()

option(VIRIAL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VIRIAL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VIRIAL_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# FFTW for the TreePM mesh, with its OpenMP threads (Debian's libfftw3-dev
# ships fftw3_omp without a .pc file).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW3_OMP_LIBRARY fftw3_omp REQUIRED)
# MPI for runs on many processes (docs/notes/parallel.md). AUTO: used when
# found; without it src/parallel links its one-process backend instead.
set(VIRIAL_MPI AUTO CACHE STRING "Build with MPI: AUTO (when found), ON (required) or OFF")
set_property(CACHE VIRIAL_MPI PROPERTY STRINGS AUTO ON OFF)
set(VIRIAL_HAVE_MPI OFF)
if(VIRIAL_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS C)
  set(VIRIAL_HAVE_MPI ON)
elseif(VIRIAL_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS C)
  set(VIRIAL_HAVE_MPI ${MPI_C_FOUND})
elseif(NOT VIRIAL_MPI STREQUAL "OFF")
  message(FATAL_ERROR "VIRIAL_MPI must be AUTO, ON or OFF (got '${VIRIAL_MPI}')")
endif()
# With MPI, TreePM's mesh lies on slabs transformed by FFTW-MPI (Debian:
# libfftw3-mpi-dev); without MPI it is not looked for.
if(VIRIAL_HAVE_MPI)
  find_library(FFTW3_MPI_LIBRARY fftw3_mpi)
  find_path(FFTW3_MPI_INCLUDE_DIR fftw3-mpi.h)
  if(NOT FFTW3_MPI_LIBRARY OR NOT FFTW3_MPI_INCLUDE_DIR)
    message(FATAL_ERROR "MPI was found but FFTW's MPI transforms were not (install libfftw3-mpi-dev, "
                        "or configure with -DVIRIAL_MPI=OFF)")
  endif()
endif()
message(STATUS "virial: MPI ${VIRIAL_HAVE_MPI}")

add_library(virial_warnings INTERFACE)
target_compile_options(virial_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unknown-pragmas)
if(VIRIAL_SANITIZE)
  # -O1 and line tables only: the sanitizers' own advice (reports keep their
  # file:line frames) at a quarter of the -O3 -g compile time.
  target_compile_options(virial_warnings INTERFACE -O1 -g1 -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer)
  target_link_options(virial_warnings INTERFACE -fsanitize=address,undefined)
endif()

# One static library per module (folder); each globs its own sources so that
# adding a file needs no edit here. Dependencies follow docs/architecture.md's layering.
function(virial_module name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(srcs)
    add_library(virial_${name} STATIC ${srcs})
  else()
    add_library(virial_${name} INTERFACE)
  endif()
  get_target_property(kind virial_${name} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(virial_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
    target_link_libraries(virial_${name} INTERFACE ${ARGN})
  else()
    target_include_directories(virial_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
    target_link_libraries(virial_${name} PUBLIC ${ARGN} virial_warnings)
  endif()
endfunction()

virial_module(core src/core Eigen3::Eigen OpenMP::OpenMP_CXX)
virial_module(tree src/tree virial_core)
# parallel: the communicator, the domain decomposition, the particle and
# ghost exchange, multi-file snapshots, the TreePM mesh's processes. Exactly
# one backend (the communicator and the mesh's slab transform) is compiled in. integrate links it (runs on several processes).
file(GLOB parallel_srcs CONFIGURE_DEPENDS src/parallel/*.cpp)
if(VIRIAL_HAVE_MPI)
  add_library(virial_parallel STATIC ${parallel_srcs} src/parallel/backend/communicator_mpi.cpp
                                     src/parallel/backend/slab_fft_mpi.cpp)
  target_include_directories(virial_parallel PRIVATE ${FFTW3_MPI_INCLUDE_DIR})
  target_link_libraries(virial_parallel PUBLIC ${FFTW3_MPI_LIBRARY} MPI::MPI_C)
  # The C API only (mpi.h would otherwise pull in the removed C++ bindings).
  target_compile_definitions(virial_parallel PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  add_library(virial_parallel STATIC ${parallel_srcs} src/parallel/backend/communicator_serial.cpp
                                     src/parallel/backend/slab_fft_serial.cpp)
endif()
target_include_directories(virial_parallel PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(virial_parallel PUBLIC virial_tree virial_io virial_gravity virial_warnings)
virial_module(gravity src/gravity virial_tree ${FFTW3_OMP_LIBRARY} PkgConfig::FFTW3)
# sqrt without errno (results unchanged) lets the gravity interaction loops
# vectorise; 512-bit vectors in the AVX-512 clones (core/simd_clones.hpp; GCC
# uses 256 by default even there). Neither changes the generic code path.
target_compile_options(virial_gravity PRIVATE -fno-math-errno -mprefer-vector-width=512)
# Ideal MHD's parameters and pair terms, which the hydro force pass evaluates.
virial_module(mhd src/mhd virial_core)
virial_module(sph src/sph virial_tree virial_mhd)
# sqrt without errno (results unchanged) lets the density pass's distance
# loops vectorise.
target_compile_options(virial_sph PRIVATE -fno-math-errno)
virial_module(io src/io virial_core hdf5::hdf5)
# cosmology: the Friedmann background and the comoving drift/kick integrals.
virial_module(cosmology src/cosmology virial_core)
# The generators include core/, sph/ (kernels, EOS helpers, the n_ngb
# default), tree/ (the glass's neighbour search) and cosmology/ (E(a), H0 and
# rho_crit of ics/cosmo) and nothing else; writing files is the caller's.
# ics/cosmo uses FFTW (single-threaded plans run from OpenMP loops, so the
# fields do not depend on the thread count).
virial_module(ics ics virial_core virial_tree virial_sph virial_cosmology PkgConfig::FFTW3)
# integrate: the physics of a step (no files); driver: the run loop and its
# files around it (docs/architecture.md).
# Sink particles (creation, accretion): gas neighbours from the tree, the
# softened pair potential from gravity.
virial_module(sinks src/sinks virial_gravity virial_tree)
# Radiative cooling and heating of the gas (docs/architecture.md's worked example).
virial_module(cooling src/cooling virial_sph)
# The UV background table (data/cooling/uv_background.txt) compiled into the
# library as a string, so runs need no data path; editing it reconfigures.
set(VIRIAL_UV_BACKGROUND_FILE ${PROJECT_SOURCE_DIR}/data/cooling/uv_background.txt)
file(READ ${VIRIAL_UV_BACKGROUND_FILE} VIRIAL_UV_BACKGROUND_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VIRIAL_UV_BACKGROUND_FILE})
configure_file(src/cooling/uv_background_table.cpp.in ${PROJECT_BINARY_DIR}/generated/uv_background_table.cpp @ONLY)
target_sources(virial_cooling PRIVATE ${PROJECT_BINARY_DIR}/generated/uv_background_table.cpp)
# Star formation: the laws and the stochastic conversion (the multiphase
# model asks the cooling function for its hot phase's rates).
virial_module(star_formation src/star_formation virial_cooling)
# Stellar feedback: the supernova energy of star particles (its gas
# properties from core/ only).
virial_module(feedback src/feedback virial_core)
virial_module(integrate src/integrate virial_gravity virial_sph virial_cosmology virial_sinks
              virial_cooling virial_star_formation virial_feedback virial_parallel)
virial_module(driver src/driver virial_integrate virial_io tomlplusplus::tomlplusplus)
# Pictures (`virial render`): SPH projections and slices, PNG through Cairo.
virial_module(render src/render virial_sph virial_io PkgConfig::CAIRO)
# sqrt without errno lets the deposit loops vectorise (results unchanged).
target_compile_options(virial_render PRIVATE -fno-math-errno)

# Halo finding (`virial fof`): friends-of-friends on the tree, the group
# properties and the catalogue file.
virial_module(halo src/halo virial_tree virial_io)

file(GLOB app_srcs CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(virial ${app_srcs})
target_link_libraries(virial PRIVATE virial_driver virial_ics virial_render virial_halo CLI11::CLI11
                      virial_warnings)
set_target_properties(virial PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(VIRIAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VIRIAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
