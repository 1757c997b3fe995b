# Library: geometry of the floating substructure, panel meshes, file formats, hydrostatics.
add_library(meshes
  src/atomic_file.cpp
  src/build.cpp
  src/cad_cgal.cpp
  src/cad_import.cpp
  src/config.cpp
  src/embree_queries.cpp
  src/hydrodyn.cpp
  src/hydrostatics.cpp
  src/json.cpp
  src/mesh.cpp
  src/mesh_io.cpp
  src/primitives.cpp
  src/quadrature.cpp
  src/resources.cpp
  src/sha256.cpp
  src/substructure.cpp
  src/symmetry.cpp
)
target_include_directories(meshes PUBLIC include)
target_link_libraries(meshes
  PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt
  PRIVATE project_options assimp::assimp embree CGAL::CGAL)

add_executable(meshes_cli src/main.cpp)
set_target_properties(meshes_cli PROPERTIES OUTPUT_NAME meshes)
target_link_libraries(meshes_cli PRIVATE meshes project_options CLI11::CLI11)
