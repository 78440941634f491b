# CLI tests of `voidspan compare` through the real executable: the runner of compare
# examples (check; the small ones run to the end with golden key numbers, the paper's
# case only checked: it takes minutes and belongs to bench/), bad input (exit 2 naming
# the field) and a stage criterion never met (exit 1, the last good state kept).
# Included from tests/cli/CMakeLists.txt; every test is labelled "cli".
set(VOIDSPAN_COMPARE_CASES ${CMAKE_CURRENT_LIST_DIR}/compare)
set(VOIDSPAN_COMPARE_OUT ${CMAKE_CURRENT_BINARY_DIR}/compare_out)
set(VOIDSPAN_COMPARE_KEYS "analytical/sag_m|numerical/sag_m|numerical/strain_max|numerical/T_max_kN_per_m|numerical/edge_displacement_left_m|numerical/edge_displacement_right_m|numerical/surface_settlement_m|numerical/preparation_wall_time_s|numerical/collapse_wall_time_s|differences/sag_m/relative")

function(voidspan_example_compare stem file)
  voidspan_cli_test(compare_check_${stem} EXIT 0 ARGS check ${file} OUT "\"kind\": \"compare\"")
  if(stem MATCHES "^paper_")
    return()  # minutes on 2 cores: bench/bench_paper_compare.sh runs it
  endif()
  set(o ${VOIDSPAN_COMPARE_OUT}/golden_${stem})
  voidspan_cli_test(golden_${stem} EXIT 0 CLEAN ${o} ARGS compare ${file} --out ${o} --json
                    KEYS ${VOIDSPAN_COMPARE_KEYS}
                    FILES ${o}/design_input.json ${o}/scene.json ${o}/result.json ${o}/report.md ${o}/sheet_profile.csv
                          ${o}/profile_numerical.csv ${o}/profile_briancon_villard.csv ${o}/compare_profiles.gp
                          ${o}/compare_normal_stress.gp ${o}/compare_shear_stress.gp
                          ${o}/simulation/stage_collapse.checkpoint
                    FILE_REGEX "${o}/sheet_profile.csv=^x_m,x_from_cavity_centre_m,sag_m,horizontal_displacement_m,strain,tension_kN_per_m,normal_stress_upper_kPa,shear_stress_upper_kPa,normal_stress_lower_kPa,shear_stress_lower_kPa"
                               "${o}/report.md=## Why they differ.*No friction over the cavity.*Mobilisation displacement"
                    GOLDEN ${VOIDSPAN_GOLDEN_DIR}/${stem}.json KIND compare EXAMPLE ${stem} LABEL regression)
  # The derived documents rerun alone: the design input gives the analytical side exactly.
  voidspan_cli_test(compare_design_input_reruns_${stem} EXIT 0 ARGS design ${o}/design_input.json --json
                    KEYS sag_m status)
  set_tests_properties(compare_design_input_reruns_${stem} PROPERTIES DEPENDS golden_${stem})
endfunction()

# voidspan_bad_compare(name command err ...): `voidspan <command> compare/<name>.json` is
# refused with exit 2, stderr matching every err (the field's JSON pointer).
function(voidspan_bad_compare name command)
  voidspan_cli_test(compare_${name} EXIT 2 ARGS ${command} ${VOIDSPAN_COMPARE_CASES}/${name}.json ERR ${ARGN})
endfunction()

set(c ${VOIDSPAN_COMPARE_CASES})
voidspan_cli_test(compare_bad_cavity_outside_box EXIT 2 ARGS compare ${c}/bad_cavity_outside_box.json --out ${VOIDSPAN_COMPARE_OUT}/bad
                  ERR "/geometry/cavity/left_edge_m: the cavity \\[0.8, 1.1\\] m must lie inside the box \\[0, 1\\] m"
                  ABSENT ${VOIDSPAN_COMPARE_OUT}/bad/scene.json)
voidspan_bad_compare(bad_sheet_shorter_than_cavity compare
                     "/geometry/sheet_length_m: the sheet \\(0.2 m\\) must be longer than the cavity \\(0.3 m\\)")
voidspan_bad_compare(bad_cavity_outside_sheet check
                     "/geometry/cavity/left_edge_m: the cavity \\[0.35, 0.65\\] m must lie on the sheet \\[0.4, 1\\] m")
voidspan_bad_compare(bad_guard_twice check "/numerical/deposition/max_time_s: give the guard once")
voidspan_bad_compare(bad_sheet_damping check "/numerical/collapse/sheet_local_alpha: must be in .0, 1.. got 1")
voidspan_bad_compare(bad_unknown_key compare "/subsoil/modulus_pa: unknown key \\(did you mean \"modulus_Pa\"\\?\\)")
# A porosity the deposition cannot reach (issue 13 §5): the search's columns (mu, mu/10,
# then zero friction) find nothing below ~0.33; 0.25 is refused before any file is written.
voidspan_cli_test(compare_bad_porosity_below_densest EXIT 2 ARGS compare ${c}/bad_porosity_below_densest.json
                  --out ${VOIDSPAN_COMPARE_OUT}/bad_porosity
                  ERR "/fill/porosity: 0.25 is below the densest fill the deposition gives: n = 0.3[0-9]+ at zero friction"
                  ABSENT ${VOIDSPAN_COMPARE_OUT}/bad_porosity/scene.json)
set(o ${VOIDSPAN_COMPARE_OUT}/fail_collapse)
voidspan_cli_test(compare_fail_collapse_not_at_rest EXIT 1 CLEAN ${o} ARGS compare ${c}/fail_collapse_not_at_rest.json --out ${o}
                  ERR "stage \"collapse\": its criterion was not met within max_steps = 200"
                  FILES ${o}/design_input.json ${o}/scene.json ${o}/simulation/last_good.checkpoint)

# A prepared embankment reused (numerical.prepared_from, issue 13 §4; docs/compare.md "A
# prepared embankment"). The collapse rerun from the golden run's
# stage_equilibrium.checkpoint skips the preparation and gives that run's result bit for
# bit: every number of result.json equal (SAME_AS, tolerance 0), only the wall times,
# the stage list and prepared_from differ. The fill's porosity in its control volume
# (issue 13 §2) must be the 0.342 asked within the example's tolerance, 0.015
# (docs/compare.md "The fill's porosity").
set(stem trapdoor_small_compare)
set(o ${VOIDSPAN_COMPARE_OUT}/golden_${stem})
set(prepared_skip stages prepared_from fill_preparation)
# voidspan_compare_variant(name json [cavity left width] [porosity p]): data/examples/<stem>.json with
# numerical.prepared_from set to the golden run's checkpoint (or not, "straight") and the
# cavity or the porosity replaced, written to the build tree as <name>.json.
function(voidspan_compare_variant name prepared)
  cmake_parse_arguments(V "" "LEFT;WIDTH;POROSITY;LOWERING_SPEED;LOWERING_DEPTH" "" ${ARGN})
  file(READ ${PROJECT_SOURCE_DIR}/data/examples/${stem}.json doc)
  if(prepared)
    string(JSON doc SET "${doc}" numerical prepared_from "\"${o}/simulation/stage_equilibrium.checkpoint\"")
  endif()
  if(V_LEFT)
    string(JSON doc SET "${doc}" geometry cavity left_edge_m ${V_LEFT})
    string(JSON doc SET "${doc}" geometry cavity width_m ${V_WIDTH})
  endif()
  if(V_POROSITY)
    string(JSON doc SET "${doc}" fill porosity ${V_POROSITY})
  endif()
  if(V_LOWERING_SPEED)
    string(JSON doc SET "${doc}" numerical collapse support_lowering
           "{\"speed_m_per_s\": ${V_LOWERING_SPEED}, \"depth_m\": ${V_LOWERING_DEPTH}}")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.json "${doc}")
endfunction()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/examples/${stem}.json)

voidspan_compare_variant(prepared_${stem} TRUE)
set(r ${VOIDSPAN_COMPARE_OUT}/prepared_${stem})
voidspan_cli_test(compare_prepared_embankment_bitwise EXIT 0 CLEAN ${r}
                  ARGS compare ${CMAKE_CURRENT_BINARY_DIR}/prepared_${stem}.json --out ${r} --json
                  SAME_AS ${o}/result.json KIND compare SAME_AS_SKIP ${prepared_skip}
                  EQUAL numerical/stages/0/name=collapse
                  RANGE numerical/preparation_wall_time_s=0:0 numerical/fill_porosity=0.327:0.357
                  KEYS numerical/prepared_from
                  FILE_REGEX "${r}/report.md=0.3[0-9]+ in its control volume.*Cavity edges.*time step [0-9.e-]+ s, limited by particles.*preparation: reused from")
set_tests_properties(compare_prepared_embankment_bitwise PROPERTIES DEPENDS golden_${stem})

# The same embankment under another cavity (0.4 m from x = 0.4 m instead of 0.3 m from
# 0.35 m): the subsoil lattice does not depend on the cavity, so the preparation of a
# straight run of that case is the golden run's, and the prepared rerun equals that
# straight run bit for bit (tolerance 0: the same preparation, a bitwise restart). The
# wider cavity sags more than the golden case's 28.4 mm (the RANGE: above 32 mm).
voidspan_compare_variant(other_cavity_${stem} FALSE LEFT 0.4 WIDTH 0.4)
voidspan_compare_variant(prepared_other_cavity_${stem} TRUE LEFT 0.4 WIDTH 0.4)
set(so ${VOIDSPAN_COMPARE_OUT}/other_cavity_${stem})
set(sp ${VOIDSPAN_COMPARE_OUT}/prepared_other_cavity_${stem})
voidspan_cli_test(compare_other_cavity_straight EXIT 0 CLEAN ${so}
                  ARGS compare ${CMAKE_CURRENT_BINARY_DIR}/other_cavity_${stem}.json --out ${so} --json
                  KEYS numerical/sag_m FILES ${so}/result.json)
voidspan_cli_test(compare_prepared_embankment_other_cavity EXIT 0 CLEAN ${sp}
                  ARGS compare ${CMAKE_CURRENT_BINARY_DIR}/prepared_other_cavity_${stem}.json --out ${sp} --json
                  SAME_AS ${so}/result.json KIND compare SAME_AS_SKIP ${prepared_skip}
                  RANGE numerical/sag_m=0.032:1 numerical/cavity/width_m=0.4:0.43
                  EQUAL numerical/stages/0/name=collapse)
set_tests_properties(compare_prepared_embankment_other_cavity PROPERTIES
                     DEPENDS "golden_${stem};compare_other_cavity_straight")

# The trapdoor lowered at 0.1 m/s by 6 cm (numerical.collapse.support_lowering) on the
# same prepared embankment: a lowering stage (the reference) then the removal, to rest.
# Measured at 0.2 / 0.1 / 0.05 / 0.025 m/s: sag 26.6 / 23.9 / 24.7 / 24.3 mm against the
# sudden removal's 30.0 mm (docs/compare.md "The lowered trapdoor"); the RANGE holds the
# slow-lowering sag, below the sudden one.
voidspan_compare_variant(lowered_${stem} TRUE LOWERING_SPEED 0.1 LOWERING_DEPTH 0.06)
set(r ${VOIDSPAN_COMPARE_OUT}/lowered_${stem})
voidspan_cli_test(compare_lowered_trapdoor EXIT 0 CLEAN ${r}
                  ARGS compare ${CMAKE_CURRENT_BINARY_DIR}/lowered_${stem}.json --out ${r} --json
                  EQUAL numerical/stages/0/name=lowering numerical/stages/0/stop_reason=time
                        numerical/stages/1/name=collapse numerical/stages/1/removed_particles=16
                  RANGE numerical/sag_m=0.020:0.0285 numerical/support_lowering/speed_m_per_s=0.1:0.1 numerical/preparation_wall_time_s=0:0
                  FILE_REGEX "${r}/report.md=lowered at 0.1 m/s by 0.06 m before it was removed")
set_tests_properties(compare_lowered_trapdoor PROPERTIES DEPENDS golden_${stem})
# Lowered by 1 cm only, less than the sag: the sheet still rests on the supports when
# they go, and the run says so.
voidspan_compare_variant(shallow_lowered_${stem} TRUE LOWERING_SPEED 0.1 LOWERING_DEPTH 0.01)
set(r ${VOIDSPAN_COMPARE_OUT}/shallow_lowered_${stem})
voidspan_cli_test(compare_lowered_trapdoor_too_shallow EXIT 0 CLEAN ${r}
                  ARGS compare ${CMAKE_CURRENT_BINARY_DIR}/shallow_lowered_${stem}.json --out ${r}
                  ERR "removed lowered supports that the sheet still pressed with [0-9.e+]+ N and [0-9]+ particles touched.*lower them deeper than the sag")
set_tests_properties(compare_lowered_trapdoor_too_shallow PROPERTIES DEPENDS golden_${stem})

# What a prepared embankment fixes may not change: another porosity is another fill.
voidspan_compare_variant(prepared_other_fill_${stem} TRUE POROSITY 0.36)
voidspan_cli_test(compare_prepared_embankment_other_fill EXIT 2
                  ARGS check ${CMAKE_CURRENT_BINARY_DIR}/prepared_other_fill_${stem}.json
                  ERR "/fill/porosity: differs from the prepared embankment's \\(0.342 in [^ ]*resolved_config.json, 0.36 here\\)")
set_tests_properties(compare_prepared_embankment_other_fill PROPERTIES DEPENDS golden_${stem})

# `check` names the model's cavity: the given edges on the uniform subsoil's cells.
voidspan_cli_test(compare_check_model_cavity EXIT 0 ARGS check ${PROJECT_SOURCE_DIR}/data/examples/paper_sinkhole_compare.json
                  ERR "the model's cavity is \\[2.00923, 4.01646\\] m \\(given \\[2, 4\\] m; subsoil cells of 0.0401446 m\\)")

# The paper's case with the faithful gradation (physics.md decision 1) is a benchmark
# (hours on 2 cores): check derives its cluster count from the gradation and the step.
voidspan_cli_test(compare_check_paper_faithful EXIT 0 ARGS check ${PROJECT_SOURCE_DIR}/bench/paper_sinkhole_faithful_compare.json
                  ERR "62059 fill clusters of D 0.02-0.04 m.*time step 1.836[0-9]*e-05 s")
