find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared/data skip when it is absent.
get_filename_component(SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

function(project_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE project_options GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SOURCE_DIR="${CMAKE_SOURCE_DIR}" SHARED_DATA_DIR="${SHARED_DATA_DIR}"
    BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(meshes)
add_subdirectory(shapefn)
add_subdirectory(bemgen)
add_subdirectory(tdsim)
add_subdirectory(fuzz)
