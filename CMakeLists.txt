cmake_minimum_required(VERSION 3.25)
project(howiwaes VERSION 0.1.0 LANGUAGES CXX)

# Hybrid offshore wind and wave energy toolchain: meshes <- shapefn <- bemgen <- tdsim.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SANITIZE "Build with AddressSanitizer, UndefinedBehaviorSanitizer and the libraries' assertions" OFF)
option(BUILD_TESTING "Build the test suite" ON)
option(FUZZ "Build the readers' libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CGAL REQUIRED)

# Warnings as errors on project code only; third-party headers come in as system includes.
add_library(project_options INTERFACE)
if(FUZZ)
  # Coverage for libFuzzer and the sanitizers on all project code; clang's warnings are not GCC's,
  # so they stay warnings here.
  target_compile_options(project_options INTERFACE -Wall -Wextra -fsanitize=fuzzer-no-link,address,undefined
                                                   -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(project_options INTERFACE -fsanitize=address,undefined)
else()
  target_compile_options(project_options INTERFACE -Wall -Wextra -Werror)
endif()
if(SANITIZE)
  # Every report is fatal (UBSan too), and Eigen's and libstdc++'s bounds assertions are on: build
  # it without NDEBUG (CMAKE_BUILD_TYPE=Debug). -O1 keeps the physics tests fast enough to run whole.
  # GCC 12's -Wmaybe-uninitialized reports false positives inside CGAL's boost::optional under ASan.
  target_compile_options(project_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                   -fno-omit-frame-pointer -O1 -g -D_GLIBCXX_ASSERTIONS
                                                   -Wno-maybe-uninitialized)
  target_link_options(project_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(meshes)
add_subdirectory(shapefn)
add_subdirectory(bemgen)
add_subdirectory(tdsim)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
elseif(FUZZ)
  add_subdirectory(tests/fuzz)
endif()
