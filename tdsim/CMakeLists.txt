# Library: the time-domain solver (extended Cummins equation): hydrodynamic database, radiation memory.
add_library(tdsim src/hydro_database.cpp src/radiation.cpp)
target_include_directories(tdsim PUBLIC include)
target_link_libraries(tdsim PUBLIC bemgen PRIVATE project_options)

# Benchmark of the radiation memory (scripts/bench_tdsim_radiation.sh); not built by default.
add_executable(bench_tdsim_radiation EXCLUDE_FROM_ALL bench/bench_radiation.cpp)
target_link_libraries(bench_tdsim_radiation PRIVATE tdsim project_options)
