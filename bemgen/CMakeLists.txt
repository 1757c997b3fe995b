# Library: the in-house low-order panel BIEM (Green functions, panel integrals, radiation and
# diffraction solver, WAMIT-format output).
add_library(bemgen src/green_function.cpp)
target_include_directories(bemgen PUBLIC include)
target_link_libraries(bemgen PUBLIC shapefn PRIVATE project_options)
