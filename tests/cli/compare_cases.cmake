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
voidspan_bad_compare(bad_unknown_key compare "/subsoil/modulus_pa: unknown key \\(did you mean \"modulus_Pa\"\\?\\)")
# A porosity the deposition cannot reach (issue 13 §5): the search's first column, at zero
# friction, is denser than nothing below ~0.33; 0.25 is refused before any file is written.
voidspan_cli_test(compare_bad_porosity_below_densest EXIT 2 ARGS compare ${c}/bad_porosity_below_densest.json
                  --out ${VOIDSPAN_COMPARE_OUT}/bad_porosity
                  ERR "/fill/porosity: 0.25 is below the densest fill the deposition gives: n = 0.3[0-9]+ at zero friction"
                  ABSENT ${VOIDSPAN_COMPARE_OUT}/bad_porosity/scene.json)
set(o ${VOIDSPAN_COMPARE_OUT}/fail_collapse)
voidspan_cli_test(compare_fail_collapse_not_at_rest EXIT 1 CLEAN ${o} ARGS compare ${c}/fail_collapse_not_at_rest.json --out ${o}
                  ERR "stage \"collapse\": its criterion was not met within max_steps = 200"
                  FILES ${o}/design_input.json ${o}/scene.json ${o}/simulation/last_good.checkpoint)

# A prepared embankment reused (numerical.prepared_from, issue 13 §4): the collapse rerun
# from the golden run's stage_equilibrium.checkpoint skips the preparation and gives that
# run's numbers: the golden values (tests/regression/golden/trapdoor_small_compare.json)
# within 0.1 %. Measured: 5e-6 to 2e-4 apart, not bit for bit (docs/compare.md, "A
# prepared embankment"); the porosity, taken at the collapse's start, is the same. Update
# the bounds with the golden file. The fill's porosity in its control volume (issue 13
# §2) must be the 0.342 asked within the example's tolerance, 0.015 (docs/compare.md
# "The fill's porosity").
set(stem trapdoor_small_compare)
set(o ${VOIDSPAN_COMPARE_OUT}/golden_${stem})
set(r ${VOIDSPAN_COMPARE_OUT}/prepared_${stem})
file(READ ${PROJECT_SOURCE_DIR}/data/examples/${stem}.json doc)
string(JSON doc SET "${doc}" numerical prepared_from "\"${o}/simulation/stage_equilibrium.checkpoint\"")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/prepared_${stem}.json "${doc}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/examples/${stem}.json)
voidspan_cli_test(compare_prepared_embankment_reused EXIT 0 CLEAN ${r}
                  ARGS compare ${CMAKE_CURRENT_BINARY_DIR}/prepared_${stem}.json --out ${r} --json
                  RANGE numerical/sag_m=0.03119899:0.03126145 numerical/strain_max=0.006129102:0.006141372
                        numerical/T_max_kN_per_m=0.6468698:0.6481648
                        numerical/edge_displacement_left_m=0.002027312:0.002031371
                        numerical/surface_settlement_m=0.02010027:0.02014051
                        numerical/expansion_coefficient=1.048811:1.050911
                        numerical/porosity=0.4368631:0.4368633 numerical/preparation_wall_time_s=0:0
                        numerical/fill_porosity=0.327:0.357
                        numerical/sheet_mass_scaling=44.29692:44.31464
                  EQUAL numerical/stages/0/name=collapse numerical/time_step/limited_by=particles
                  KEYS numerical/prepared_from
                  FILE_REGEX "${r}/report.md=0.3[0-9]+ in its control volume.*time step [0-9.e-]+ s, limited by particles.*preparation: reused from")
set_tests_properties(compare_prepared_embankment_reused PROPERTIES DEPENDS golden_${stem})
