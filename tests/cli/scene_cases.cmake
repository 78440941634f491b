# CLI tests of `voidspan check` / `voidspan simulate` on scenes, through the real
# executable: the runner of scene examples, bad inputs (exit 2 naming the field), a
# runtime failure (exit 1), the --json summary and a checkpoint round trip.
# Included from tests/cli/CMakeLists.txt; every test is labelled "cli".
set(VOIDSPAN_SCENE_CASES ${CMAKE_CURRENT_LIST_DIR}/scenes)
set(VOIDSPAN_SCENE_OUT ${CMAKE_CURRENT_BINARY_DIR}/scene_out)
set(VOIDSPAN_SUMMARY_KEYS "steps|time_s|particles|contacts|kinetic_energy_J|wall_time_s|particle_steps_per_s|threads")

# voidspan_scene_test(NAME EXIT code ARGS a b ... [ERR re ...] [OUT re ...] [KEYS k ...] [FILES f ...])
function(voidspan_scene_test name)
  voidspan_cli_test(scene_${name} CLEAN ${VOIDSPAN_SCENE_OUT}/${name} ${ARGN})
endfunction()

# voidspan_bad_scene(name command err ...): `voidspan <command> scenes/<name>.json` is
# refused with exit 2, stderr matching every err (the field's JSON pointer).
function(voidspan_bad_scene name command)
  voidspan_scene_test(${name} EXIT 2 ARGS ${command} ${VOIDSPAN_SCENE_CASES}/${name}.json ERR ${ARGN})
endfunction()

# The runner of "kind": "scene" examples (examples.cmake calls it for every one): the
# example validates with `check` and runs (the small ones to the end, the 10,000-particle
# benchmarks for 10 steps on 2 threads: their full runs belong to bench/), its --json
# summary holding the numbers of its golden file tests/regression/golden/<stem>.json.
# An example that restarts from another example's checkpoint (restart_source_<stem>)
# is run as a copy whose restart_from points at the checkpoint that the other
# example's run writes (a fixture), since a fresh clone has none.
set(restart_source_bench_clusters_10000 bench_clusters_settle)
function(voidspan_example_scene stem file)
  set(scene ${file})
  set(source ${restart_source_${stem}})
  if(source)
    file(READ ${file} json)
    string(JSON json SET "${json}" restart_from "\"${VOIDSPAN_SCENE_OUT}/golden_${source}/checkpoint.bin\"")
    set(scene ${CMAKE_CURRENT_BINARY_DIR}/restart_examples/${stem}.json)
    file(WRITE ${scene} "${json}")
  endif()
  voidspan_scene_test(check_${stem} EXIT 0 ARGS check ${scene} OUT "\"kind\": \"scene\"")
  set(out ${VOIDSPAN_SCENE_OUT}/golden_${stem})
  set(extra)
  if(stem MATCHES "^bench_|^paper_")  # minutes to hours: the golden pins the first steps
    set(extra --steps 10 --threads 2)
  endif()
  voidspan_cli_test(golden_${stem} EXIT 0 CLEAN ${out} ARGS simulate ${scene} --out ${out} --json ${extra}
                    KEYS ${VOIDSPAN_SUMMARY_KEYS} FILES ${out}/resolved_config.json
                    GOLDEN ${VOIDSPAN_GOLDEN_DIR}/${stem}.json KIND scene EXAMPLE ${stem} LABEL regression)
  if(source)
    # The source example's test may be added later: set its side at the end of the
    # directory (EVAL, so that the names are expanded now, not then).
    cmake_language(EVAL CODE "cmake_language(DEFER CALL set_tests_properties golden_${source} PROPERTIES FIXTURES_SETUP checkpoint_${stem})")
    set_tests_properties(scene_check_${stem} golden_${stem} PROPERTIES FIXTURES_REQUIRED checkpoint_${stem})
  endif()
endfunction()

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
voidspan_bad_scene(bad_unknown_key simulate "/time_step/dt: unknown key \\(did you mean \"dt_s\"\\?\\)")
voidspan_bad_scene(bad_negative_stiffness simulate "/materials/0/normal_stiffness_N_per_m: .*> 0 N/m, got -1")
voidspan_bad_scene(bad_negative_friction simulate "/materials/0/friction_coefficient: .*>= 0, got -0.1")
voidspan_bad_scene(bad_inner_skin_fraction simulate "/neighbors/inner_skin_fraction: must be in \\[0, 1\\], got 1.5")
voidspan_bad_scene(bad_servo_gain simulate "/walls/0/faces/zmax/gain: must be in \\(0, 1\\], got 1.5")
voidspan_scene_test(servo_box_runs EXIT 0 ARGS simulate ${s}/servo_box.json --json KEYS steps contacts EQUAL steps=3000)
voidspan_bad_scene(bad_zero_radius simulate "/sources/0/items/0/diameter_m: .*> 0 m, got 0")
voidspan_bad_scene(bad_dt_too_large simulate "/time_step/dt_s")
voidspan_scene_test(check_runs_engine_checks EXIT 2 ARGS check ${s}/bad_dt_too_large.json ERR "/time_step/dt_s = 0.01 s is above the stable limit")
voidspan_bad_scene(bad_unknown_material simulate "/walls/0/material: .*did you mean \"sand\"")
voidspan_bad_scene(bad_all_fixed_without_dt check "/time_step/dt_s: is required when no particle can move")
voidspan_bad_scene(bad_inverted_box simulate "/domain/max_m/0: must be > 0.5 m, the value of /domain/min_m/0 \\(a box needs min < max on every axis\\), got -0.5 m")
voidspan_bad_scene(bad_two_run_criteria simulate "/run: must give at most one run-length criterion, got 2")
voidspan_bad_scene(bad_several_errors check "4 errors" "/materials/0/density: unknown key" "/sources/0/items/1/diameter_m" "/damping/local_alpha" "/run:")
voidspan_bad_scene(bad_unsatisfiable_cloud simulate "/sources/0/count: cannot be satisfied")
voidspan_bad_scene(bad_jammed_cloud simulate "/sources/0")
voidspan_bad_scene(bad_malformed simulate "bad_malformed.json:1:[0-9]+: malformed JSON")
voidspan_bad_scene(bad_missing_checkpoint simulate "/restart_from: file not found")
voidspan_scene_test(bad_foreign_checkpoint EXIT 2 ARGS simulate ${s}/bad_foreign_checkpoint.json --out ${VOIDSPAN_SCENE_OUT}/bad_foreign_checkpoint ERR "/restart_from")
voidspan_scene_test(bad_threads_option EXIT 2 ARGS simulate ${s}/good_two_spheres.json --threads 0)

# Runtime failures: exit 1, the message names the step (and the last good state is written).
voidspan_scene_test(fail_runaway EXIT 1 ARGS simulate ${s}/fail_runaway.json --out ${VOIDSPAN_SCENE_OUT}/fail_runaway
                    ERR "simulation failed: .*step" "last good state")
voidspan_scene_test(fail_coincident_nan EXIT 1 ARGS simulate ${s}/fail_coincident_nan.json --out ${VOIDSPAN_SCENE_OUT}/fail_coincident_nan
                    ERR "simulation failed: .*step")
voidspan_scene_test(fail_sheet_pass_through_node EXIT 1
                    ARGS simulate ${s}/fail_sheet_pass_through_node.json --out ${VOIDSPAN_SCENE_OUT}/fail_sheet_pass_through_node
                    ERR "particle id 0 passed through sheet /sheets/0 .*at element [0-9]+ \\(node contact\\) at step [0-9]+")

add_test(NAME scene_checkpoint_round_trip
         COMMAND ${CMAKE_COMMAND} -DEXE=${VOIDSPAN_EXE} -DSCENE=${s}/good_two_spheres.json
                 -DWORK=${VOIDSPAN_SCENE_OUT}/checkpoint -P ${CMAKE_CURRENT_LIST_DIR}/checkpoint_case.cmake)
set_tests_properties(scene_checkpoint_round_trip PROPERTIES LABELS "cli" TIMEOUT 120)

# A resolved config (check output, simulate's resolved_config.json) reads back as itself.
foreach(stem settle_small_scene clusters_small_scene trapdoor_small_scene)
  add_test(NAME scene_resolved_round_trip_${stem}
           COMMAND ${CMAKE_COMMAND} -DEXE=${VOIDSPAN_EXE} -DSCENE=${PROJECT_SOURCE_DIR}/data/examples/${stem}.json
                   -DWORK=${VOIDSPAN_SCENE_OUT}/round_trip_${stem} -P ${CMAKE_CURRENT_LIST_DIR}/scene_round_trip_case.cmake)
  set_tests_properties(scene_resolved_round_trip_${stem} PROPERTIES LABELS "cli" TIMEOUT 240)
endforeach()

# Issue 15 finding 4: a scene that cannot fit in memory is refused before it is built,
# with the estimate and what the machine has (1e9 spheres: about 1 TB, on a machine of
# 24 GB), at once; and the estimate is within a factor 2 of the peak resident memory
# that bench_packed_10000 measures (memory_estimate_case.cmake).
voidspan_scene_test(bad_cloud_too_big_for_memory EXIT 2 ARGS check ${s}/bad_cloud_too_big_for_memory.json MAX_SECONDS 5
                    ERR "needs about [0-9.]+ TB \\(1e\\+09 spheres, [0-9.e+]+ neighbour pairs\\), more than the [0-9.]+ [kMGT]B this machine has available")
add_test(NAME scene_memory_estimate_bench_packed
         COMMAND ${CMAKE_COMMAND} -DEXE=${VOIDSPAN_EXE} -DSCENE=${PROJECT_SOURCE_DIR}/data/examples/bench_packed_10000.json
                 -DOUT=${VOIDSPAN_SCENE_OUT}/memory_estimate -P ${CMAKE_CURRENT_LIST_DIR}/memory_estimate_case.cmake)
set_tests_properties(scene_memory_estimate_bench_packed PROPERTIES LABELS cli TIMEOUT 120)

# Staged scenes (stages, actions, regions, rest, elastic supports, start_stage).
voidspan_bad_scene(bad_stage_duplicate_name simulate "/stages/1/name: duplicate stage name \"drop\"")
voidspan_bad_scene(bad_stage_unknown_action simulate "/stages/0/actions/0/kind: .*explode")
voidspan_bad_scene(bad_stage_inverted_region simulate "/stages/0/actions/0/region/max_m/0: must be > 0 m")
voidspan_bad_scene(bad_support_without_vertical_only simulate "/sources/0/elastic_support: needs spheres with \"mobility\": \"vertical_only\"")
voidspan_bad_scene(bad_lower_support_without_supports simulate "/stages/0/actions/0/speed_m_per_s: must be a finite number > 0 m/s, got -0.1.*/stages/0/actions/0: .lower_support. needs spheres on an elastic support")
voidspan_bad_scene(bad_start_stage_unknown simulate "/start_stage: .*\"trapdoor\"")
voidspan_bad_scene(bad_stages_and_run simulate "/stages: and /run are both given")
set(o ${VOIDSPAN_SCENE_OUT}/fail_rest_never_met)
voidspan_scene_test(fail_rest_never_met EXIT 1 ARGS simulate ${s}/fail_rest_never_met.json --out ${o}
                    ERR "stage \"drop\": its criterion was not met within max_steps = 50 steps; reached: .*max particle speed .*\\(limit 1e-09\\)"
                        "last good state"
                    FILES ${o}/stage_drop.checkpoint ${o}/last_good.checkpoint)
# The guard in simulated time (run.max_time_s): 0.0005 s at dt = 1e-5 s is 50 steps.
set(o ${VOIDSPAN_SCENE_OUT}/fail_rest_never_met_time)
voidspan_scene_test(fail_rest_never_met_time EXIT 1 ARGS simulate ${s}/fail_rest_never_met_time.json --out ${o}
                    ERR "stage \"drop\": its criterion was not met within max_time_s = 0.0005 s \\(50 steps\\); reached: "
                        "raise /stages/0/run/max_time_s"
                    FILES ${o}/last_good.checkpoint)
voidspan_bad_scene(bad_guard_twice simulate "/stages/0/run/max_time_s: give the guard once")
voidspan_bad_scene(bad_sag_rate_without_sheet check "/stages/0/run/rest/max_sheet_sag_rate_m_per_s: needs a sheet")
voidspan_bad_scene(bad_sheet_damping check "3 errors" "/damping/sheet_local_alpha: must be in .0, 1.. got 1.5" "/damping/sheet_local_alpha: needs a sheet" "/stages/0/damping/sheet_local_alpha: needs a sheet")
set(o ${VOIDSPAN_SCENE_OUT}/staged_outputs)
voidspan_scene_test(staged_outputs EXIT 0 ARGS simulate ${s}/staged_two_spheres.json --out ${o} --json
                    OUT "\"run_stages\"" "\"removed_particles\": 1" "\"stop_reason\": \"rest\""
                    ERR "stage settle: .*1 particle\\(s\\) removed" "removed no particle"
                    FILES ${o}/stage_drop.checkpoint ${o}/stage_settle.checkpoint
                    FILE_REGEX "${o}/time_series.csv=,wall_floor_force_z_N,stage\n0,.*,drop\n"
                               "${o}/time_series.csv=,settle\n"
                               "${o}/vtu/particles_0000000200.vtu=displacement_m")
