# CLI tests of `voidspan check` / `voidspan simulate` on scenes, through the real
# executable: every scene example in data/examples, bad inputs (exit 2 naming the
# field), a runtime failure (exit 1), the --json summary and a checkpoint round trip.
# Included from tests/cli/CMakeLists.txt; every test is labelled "cli".
set(VOIDSPAN_SCENE_CASES ${CMAKE_CURRENT_LIST_DIR}/scenes)
set(VOIDSPAN_SCENE_OUT ${CMAKE_CURRENT_BINARY_DIR}/scene_out)
set(VOIDSPAN_SUMMARY_KEYS "steps|time_s|particles|contacts|kinetic_energy_J|wall_time_s|particle_steps_per_s|threads")

# voidspan_scene_test(NAME EXIT code ARGS a b ... [ERR re ...] [OUT re ...] [KEYS k ...] [FILES f ...])
function(voidspan_scene_test name)
  voidspan_cli_test(scene_${name} CLEAN ${VOIDSPAN_SCENE_OUT}/${name} ${ARGN})
endfunction()

# Every scene example validates; the small ones run to the end, the 10,000-particle
# benchmarks run a few steps (their full runs belong to bench/, not the test suite).
# An example that restarts from another example's checkpoint (restart_source_<stem>)
# is tested as a copy whose restart_from points at the checkpoint that the other
# example's run test writes (a fixture), since a fresh clone has none.
set(restart_source_bench_clusters_10000 bench_clusters_settle)
file(GLOB scene_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/examples/*scene*.json
     ${PROJECT_SOURCE_DIR}/data/examples/bench_*.json)
list(FILTER scene_examples EXCLUDE REGEX "triaxial")  # kind "triaxial": triaxial_cases.cmake
foreach(f ${scene_examples})
  get_filename_component(stem ${f} NAME_WE)
  set(scene ${f})
  if(DEFINED restart_source_${stem})
    file(READ ${f} json)
    string(JSON json SET "${json}" restart_from "\"${VOIDSPAN_SCENE_OUT}/run_${restart_source_${stem}}/checkpoint.bin\"")
    set(scene ${CMAKE_CURRENT_BINARY_DIR}/restart_examples/${stem}.json)
    file(WRITE ${scene} "${json}")
  endif()
  voidspan_scene_test(check_${stem} EXIT 0 ARGS check ${scene} OUT "\"kind\": \"scene\"")
  set(out ${VOIDSPAN_SCENE_OUT}/run_${stem})
  set(extra)
  if(stem MATCHES "^bench_")
    set(extra --steps 10 --threads 2)
  endif()
  voidspan_scene_test(run_${stem} EXIT 0 ARGS simulate ${scene} --out ${out} --json ${extra}
                      KEYS ${VOIDSPAN_SUMMARY_KEYS} FILES ${out}/resolved_config.json)
endforeach()
foreach(f ${scene_examples})  # after the loop: the source example's test may come later
  get_filename_component(stem ${f} NAME_WE)
  if(DEFINED restart_source_${stem})
    set_tests_properties(scene_run_${restart_source_${stem}} PROPERTIES FIXTURES_SETUP checkpoint_${stem})
    set_tests_properties(scene_check_${stem} scene_run_${stem} PROPERTIES FIXTURES_REQUIRED checkpoint_${stem})
  endif()
endforeach()

set(s ${VOIDSPAN_SCENE_CASES})
voidspan_scene_test(summary_json EXIT 0 ARGS simulate ${s}/good_two_spheres.json --out ${VOIDSPAN_SCENE_OUT}/summary_json --json
                    KEYS ${VOIDSPAN_SUMMARY_KEYS} OUT "\"particles\": 2" "\"steps\": 200")
voidspan_scene_test(steps_override EXIT 0 ARGS simulate ${s}/good_two_spheres.json --out ${VOIDSPAN_SCENE_OUT}/steps_override --json --steps 20 --threads 2
                    OUT "\"steps\": 20" "\"threads\": 2" FILES ${VOIDSPAN_SCENE_OUT}/steps_override/resolved_config.json)

# Output files: VTU series with real times in the .pvd, CSV header with units, resolved config.
set(o ${VOIDSPAN_SCENE_OUT}/outputs_written)
voidspan_scene_test(outputs_written EXIT 0 ARGS simulate ${PROJECT_SOURCE_DIR}/data/examples/settle_small_scene.json --out ${o} --steps 1000
                    FILES ${o}/vtu/particles.pvd ${o}/vtu/contacts.pvd ${o}/vtu/walls.pvd ${o}/vtu/particles_0000001000.vtu
                    FILE_REGEX "${o}/vtu/particles.pvd=<DataSet timestep=\"0\.0[0-9]+\" group=\"\" part=\"0\" file=\"particles_0000001000.vtu\"/>"
                               "${o}/vtu/particles_0000001000.vtu=<Piece NumberOfPoints=\"300\" NumberOfCells=\"300\">"
                               "${o}/time_series.csv=^step,time_s,kinetic_energy_J,elastic_energy_J,friction_dissipation_J,damping_dissipation_J,gravity_work_J,wall_work_J,unbalanced_force_ratio,coordination_number,contacts,wall_box.xmin_force_x_N"
                               "${o}/resolved_config.json=\"voidspan_version\": \"[0-9]")

# Bad input: exit 2, the message names the field.
voidspan_scene_test(bad_unknown_key EXIT 2 ARGS simulate ${s}/bad_unknown_key.json ERR "/time_step/dt: unknown key \\(did you mean \"dt_s\"\\?\\)")
voidspan_scene_test(bad_negative_stiffness EXIT 2 ARGS simulate ${s}/bad_negative_stiffness.json ERR "/materials/0/normal_stiffness_N_per_m: .*> 0 N/m, got -1")
voidspan_scene_test(bad_negative_friction EXIT 2 ARGS simulate ${s}/bad_negative_friction.json ERR "/materials/0/friction_coefficient: .*>= 0, got -0.1")
voidspan_scene_test(bad_inner_skin_fraction EXIT 2 ARGS simulate ${s}/bad_inner_skin_fraction.json ERR "/neighbors/inner_skin_fraction: must be in \\[0, 1\\], got 1.5")
voidspan_scene_test(bad_zero_radius EXIT 2 ARGS simulate ${s}/bad_zero_radius.json ERR "/sources/0/items/0/diameter_m: .*> 0 m, got 0")
voidspan_scene_test(bad_dt_too_large EXIT 2 ARGS simulate ${s}/bad_dt_too_large.json ERR "/time_step/dt_s")
voidspan_scene_test(check_runs_engine_checks EXIT 2 ARGS check ${s}/bad_dt_too_large.json ERR "/time_step/dt_s = 0.01 s is above the stable limit")
voidspan_scene_test(bad_unknown_material EXIT 2 ARGS simulate ${s}/bad_unknown_material.json ERR "/walls/0/material: .*did you mean \"sand\"")
voidspan_scene_test(bad_inverted_box EXIT 2 ARGS simulate ${s}/bad_inverted_box.json ERR "/domain/max_m: box minimum must be below its maximum along x")
voidspan_scene_test(bad_two_run_criteria EXIT 2 ARGS simulate ${s}/bad_two_run_criteria.json ERR "/run: must give exactly one of")
voidspan_scene_test(bad_several_errors EXIT 2 ARGS check ${s}/bad_several_errors.json
                    ERR "4 errors" "/materials/0/density: unknown key" "/sources/0/items/1/diameter_m" "/damping/local_alpha" "/run:")
voidspan_scene_test(bad_unsatisfiable_cloud EXIT 2 ARGS simulate ${s}/bad_unsatisfiable_cloud.json ERR "/sources/0/count: cannot be satisfied")
voidspan_scene_test(bad_jammed_cloud EXIT 2 ARGS simulate ${s}/bad_jammed_cloud.json ERR "/sources/0")
voidspan_scene_test(bad_malformed EXIT 2 ARGS simulate ${s}/bad_malformed.json ERR "bad_malformed.json:1:[0-9]+: malformed JSON")
voidspan_scene_test(bad_missing_checkpoint EXIT 2 ARGS simulate ${s}/bad_missing_checkpoint.json ERR "/restart_from: file not found")
voidspan_scene_test(bad_foreign_checkpoint EXIT 2 ARGS simulate ${s}/bad_foreign_checkpoint.json --out ${VOIDSPAN_SCENE_OUT}/bad_foreign_checkpoint ERR "/restart_from")
voidspan_scene_test(bad_threads_option EXIT 2 ARGS simulate ${s}/good_two_spheres.json --threads 0)

# Runtime failures: exit 1, the message names the step (and the last good state is written).
voidspan_scene_test(fail_runaway EXIT 1 ARGS simulate ${s}/fail_runaway.json --out ${VOIDSPAN_SCENE_OUT}/fail_runaway
                    ERR "simulation failed: .*step" "last good state")
voidspan_scene_test(fail_coincident_nan EXIT 1 ARGS simulate ${s}/fail_coincident_nan.json --out ${VOIDSPAN_SCENE_OUT}/fail_coincident_nan
                    ERR "simulation failed: .*step")

add_test(NAME scene_checkpoint_round_trip
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:voidspan> -DSCENE=${s}/good_two_spheres.json
                 -DWORK=${VOIDSPAN_SCENE_OUT}/checkpoint -P ${CMAKE_CURRENT_LIST_DIR}/checkpoint_case.cmake)
set_tests_properties(scene_checkpoint_round_trip PROPERTIES LABELS "cli" TIMEOUT 120)

# A resolved config (check output, simulate's resolved_config.json) reads back as itself.
foreach(stem settle_small_scene clusters_small_scene)
  add_test(NAME scene_resolved_round_trip_${stem}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:voidspan> -DSCENE=${PROJECT_SOURCE_DIR}/data/examples/${stem}.json
                   -DWORK=${VOIDSPAN_SCENE_OUT}/round_trip_${stem} -P ${CMAKE_CURRENT_LIST_DIR}/scene_round_trip_case.cmake)
  set_tests_properties(scene_resolved_round_trip_${stem} PROPERTIES LABELS "cli" TIMEOUT 240)
endforeach()
