# The readers' fuzz targets (fuzz_targets.hpp): the corpus replay in the unit tests, and with
# -DFUZZ=ON (clang, scripts/fuzz.sh) one libFuzzer binary per target.
add_library(fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(fuzz_targets PUBLIC tdsim bemgen shapefn meshes PRIVATE project_options)
target_compile_definitions(fuzz_targets PRIVATE SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

if(BUILD_TESTING)
  project_test(test_fuzz_corpus test_fuzz_corpus.cpp)
  target_link_libraries(test_fuzz_corpus PRIVATE fuzz_targets)
endif()

if(FUZZ)
  foreach(name gdf modes wamit_1 wamit_3 wamit_hst bts mooring_file aerodyn_blade aerodyn_airfoil turbine_file
               model_file study_file tags sidecar elevation substructure bemgen_case stl obj)
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE fuzz_targets project_options)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
