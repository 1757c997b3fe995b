# Library: generalized modes of the WEC joints (shape functions, kinematic map T, mass matrix,
# gravity stiffness, .modes files, clearance checks).
add_library(shapefn src/kinematics.cpp src/modes_file.cpp src/shape_functions.cpp)
target_include_directories(shapefn PUBLIC include)
target_link_libraries(shapefn PUBLIC meshes PRIVATE project_options)

add_executable(shapefn_cli src/main.cpp)
set_target_properties(shapefn_cli PROPERTIES OUTPUT_NAME shapefn)
target_link_libraries(shapefn_cli PRIVATE shapefn project_options CLI11::CLI11)
