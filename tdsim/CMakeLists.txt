# Library: the time-domain solver (extended Cummins equation): hydrodynamic database, radiation memory.
add_library(tdsim src/hydro_database.cpp src/radiation.cpp)
target_include_directories(tdsim PUBLIC include)
target_link_libraries(tdsim PUBLIC bemgen PRIVATE project_options)
