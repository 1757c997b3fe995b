# Library: the extended Cummins time-domain solver (hydro database, radiation memory, waves,
# structure, force models, integrators, analyses) and its CLI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
add_library(tdsim src/analysis.cpp src/checkpoint.cpp src/component.cpp src/components.cpp src/hydro_database.cpp src/integrators.cpp
                  src/model_config.cpp src/multibody.cpp src/provenance.cpp src/simulation.cpp src/structure/structure.cpp src/structure/beam.cpp src/structure/frame_chain.cpp src/structure/turbine_structure.cpp src/system.cpp
                  src/waves/waves.cpp src/hydro/morison_drag.cpp src/hydro/wave_excitation.cpp
                  src/hydro/radiation/convolution.cpp src/hydro/radiation/memory.cpp src/hydro/radiation/nnls.cpp
                  src/hydro/radiation/passivity.cpp src/hydro/radiation/retardation.cpp
                  src/hydro/radiation/state_space.cpp src/hydro/radiation/state_space_fit.cpp src/mooring/catenary.cpp
                  src/mooring/catenary_mooring.cpp src/mooring/lumped_mooring.cpp src/mooring/mooring_file.cpp
                  src/mooring/mooring_system.cpp src/pto/power_take_off.cpp src/wind/bts_file.cpp src/wind/kaimal.cpp
                  src/wind/wind_field.cpp src/aero/aerodyn_files.cpp src/aero/bem.cpp src/aero/polar.cpp
                  src/aero/rotor.cpp src/aero/tower_influence.cpp src/aero/dynamic_stall.cpp
                  src/aero/dynamic_inflow.cpp src/control/baseline_controller.cpp src/control/discon_controller.cpp
                  src/turbine/turbine.cpp src/turbine/turbine_definition.cpp src/batch/study.cpp src/batch/batch.cpp)
target_include_directories(tdsim PUBLIC include)
set_source_files_properties(src/provenance.cpp PROPERTIES COMPILE_DEFINITIONS TDSIM_VERSION="${PROJECT_VERSION}")
# From bemgen only its file format (wamit_format): the solver and its OpenMP stay out.
target_link_libraries(tdsim PUBLIC shapefn wamit_format PRIVATE project_options PkgConfig::FFTW3 ${CMAKE_DL_LIBS})
# The lumped-mass lines' loops over segments and nodes vectorize only when sqrt need not set errno
# (no argument there is negative).
set_source_files_properties(src/mooring/lumped_mooring.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# The CLI alone speaks MPI (mpirun -n K tdsim batch study.yaml: ranks take cases from rank 0).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(tdsim_cli src/main.cpp src/batch/mpi_exchange.cpp)
set_target_properties(tdsim_cli PROPERTIES OUTPUT_NAME tdsim)
target_link_libraries(tdsim_cli PRIVATE tdsim project_options CLI11::CLI11 MPI::MPI_CXX)

# Benchmark of the radiation memory (scripts/bench_tdsim_radiation.sh); not built by default.
add_executable(bench_tdsim_radiation EXCLUDE_FROM_ALL bench/bench_radiation.cpp)
target_link_libraries(bench_tdsim_radiation PRIVATE tdsim project_options)

# Benchmark of the mooring lines (scripts/bench_tdsim_mooring.sh); not built by default.
add_executable(bench_tdsim_mooring EXCLUDE_FROM_ALL bench/bench_mooring.cpp)
target_link_libraries(bench_tdsim_mooring PRIVATE tdsim project_options)
target_include_directories(bench_tdsim_mooring PRIVATE ${CMAKE_SOURCE_DIR}/tests/tdsim)  # the OC3 lines
# Benchmark of the Kaimal generator and the full-field lookup (scripts/bench_tdsim_wind.sh).
add_executable(bench_tdsim_wind EXCLUDE_FROM_ALL bench/bench_wind.cpp)
target_link_libraries(bench_tdsim_wind PRIVATE tdsim project_options)
# Benchmark of the BEM rotor (scripts/bench_tdsim_bem.sh); not built by default.
add_executable(bench_tdsim_bem EXCLUDE_FROM_ALL bench/bench_bem.cpp)
target_link_libraries(bench_tdsim_bem PRIVATE tdsim project_options fmt::fmt)
