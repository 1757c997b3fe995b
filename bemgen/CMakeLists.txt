# The WAMIT file contract (.1 .3 .hst, the .out, bemgen's sidecar): writer and reader in one small
# library, which bemgen writes through and tdsim reads through.
add_library(wamit_format src/format/sidecar.cpp src/format/wamit.cpp src/format/wamit_out.cpp)
target_include_directories(wamit_format PUBLIC include)
target_link_libraries(wamit_format PUBLIC meshes PRIVATE project_options)

# Library: the in-house low-order panel BIEM (Green functions, panel integrals, radiation and
# diffraction solver, hydrostatics) and its CLI.
find_package(OpenMP REQUIRED)
add_library(bemgen src/case.cpp src/conditioning.cpp src/distribute.cpp src/finite_depth_green.cpp src/green_function.cpp src/hydrostatics.cpp
                   src/lid.cpp src/panel_integrals.cpp src/solver.cpp src/wave_table.cpp)
target_include_directories(bemgen PUBLIC include)
target_link_libraries(bemgen PUBLIC shapefn OpenMP::OpenMP_CXX PRIVATE project_options lapacke openblas CGAL::CGAL)

# The CLI alone speaks MPI (mpirun -n K bemgen case.yaml: frequencies split across ranks).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(bemgen_cli src/main.cpp src/mpi_job.cpp)
set_target_properties(bemgen_cli PROPERTIES OUTPUT_NAME bemgen)
target_link_libraries(bemgen_cli PRIVATE bemgen wamit_format project_options CLI11::CLI11 MPI::MPI_CXX)
