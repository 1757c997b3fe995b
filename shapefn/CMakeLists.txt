# Library: generalized modes of the WEC joints (shape functions, kinematic map T, mass matrix).
add_library(shapefn src/kinematics.cpp)
target_include_directories(shapefn PUBLIC include)
target_link_libraries(shapefn PUBLIC meshes PRIVATE project_options)
