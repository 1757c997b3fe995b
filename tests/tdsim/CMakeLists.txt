foreach(topic hydro_database radiation structure waves system cli multibody analysis nnls morison_drag power_take_off
              linear_terms hydro_components catenary catenary_mooring mooring_file lumped_mooring wind bem
              dynamic_stall dynamic_inflow
              aerodyn_files baseline_controller discon_controller turbine beam frame_chain turbine_structure batch
              windwec_study checkpoint)
  project_test(test_tdsim_${topic} test_${topic}.cpp)
  target_link_libraries(test_tdsim_${topic} PRIVATE tdsim fmt::fmt)
  target_include_directories(test_tdsim_${topic} PRIVATE ${CMAKE_SOURCE_DIR}/tests/meshes)
endforeach()

# The DISCON libraries of test_discon_controller (C, no dependencies): the NREL 5 MW baseline
# written again from DISCON.f90, the same without the checkpoint calls, and one without the DISCON
# symbol. Built into the build tree; the test finds them by their paths.
enable_language(C)
add_library(discon_baseline SHARED discon_baseline/discon_baseline.c)
add_library(discon_nocheckpoint SHARED discon_baseline/discon_baseline.c)
target_compile_definitions(discon_nocheckpoint PRIVATE NO_CHECKPOINT)
add_library(discon_nosymbol SHARED discon_baseline/discon_nosymbol.c)
foreach(library discon_baseline discon_nocheckpoint discon_nosymbol)
  target_link_libraries(${library} PRIVATE project_options)
  set_target_properties(${library} PROPERTIES C_STANDARD 99 C_VISIBILITY_PRESET hidden)
endforeach()
target_link_libraries(discon_baseline PRIVATE m)
target_link_libraries(discon_nocheckpoint PRIVATE m)
add_dependencies(test_tdsim_discon_controller discon_baseline discon_nocheckpoint discon_nosymbol)
add_dependencies(test_tdsim_turbine discon_baseline)
target_compile_definitions(test_tdsim_turbine PRIVATE DISCON_BASELINE_LIBRARY="$<TARGET_FILE:discon_baseline>")
target_compile_definitions(test_tdsim_discon_controller PRIVATE
  DISCON_BASELINE_LIBRARY="$<TARGET_FILE:discon_baseline>" DISCON_NOSYMBOL_LIBRARY="$<TARGET_FILE:discon_nosymbol>"
  DISCON_NOCHECKPOINT_LIBRARY="$<TARGET_FILE:discon_nocheckpoint>")

# The batch runner starts tdsim itself; mpirun as CMake found it (the MPI test skips without it).
add_dependencies(test_tdsim_batch tdsim_cli)
target_compile_definitions(test_tdsim_batch PRIVATE MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_tdsim_windwec_study meshes_cli shapefn_cli bemgen_cli tdsim_cli)

# The resume test interrupts the CLI too, and resumes a run on the DISCON library (refused on one
# without the checkpoint calls).
add_dependencies(test_tdsim_checkpoint tdsim_cli discon_baseline discon_nocheckpoint)
target_compile_definitions(test_tdsim_checkpoint PRIVATE DISCON_BASELINE_LIBRARY="$<TARGET_FILE:discon_baseline>"
  DISCON_NOCHECKPOINT_LIBRARY="$<TARGET_FILE:discon_nocheckpoint>")
