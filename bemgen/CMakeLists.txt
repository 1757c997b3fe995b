# Library: the in-house low-order panel BIEM (Green functions, panel integrals, radiation and
# diffraction solver, WAMIT-format output).
find_package(OpenMP REQUIRED)
add_library(bemgen src/green_function.cpp src/panel_integrals.cpp src/solver.cpp)
target_include_directories(bemgen PUBLIC include)
target_link_libraries(bemgen PUBLIC shapefn OpenMP::OpenMP_CXX PRIVATE project_options)
