# CLI tests of `voidspan triaxial` (docs/triaxial.md) through the real executable: the
# examples validate, the quick one runs with its files, bad inputs exit 2 naming the
# JSON pointer. Included from tests/cli/CMakeLists.txt; every test is labelled "cli".
set(VOIDSPAN_TRIAXIAL_CASES ${CMAKE_CURRENT_LIST_DIR}/triaxial)
set(VOIDSPAN_TRIAXIAL_OUT ${CMAKE_CURRENT_BINARY_DIR}/triaxial_out)

# The runners of "kind": "triaxial" and "calibration" examples (examples.cmake): each
# validates with `check`; triaxial_quick also runs below (golden_triaxial_quick, with its
# golden file). The other triaxial and calibration examples take minutes: they are
# benchmarks (bench/), checked here only.
function(voidspan_example_triaxial stem file)
  voidspan_cli_test(triaxial_check_${stem} EXIT 0 ARGS check ${file} OUT "\"kind\": \"triaxial\"")
  if(stem STREQUAL "triaxial_quick")  # the only one short enough for the suite
    set(out ${VOIDSPAN_TRIAXIAL_OUT}/quick)
    voidspan_cli_test(golden_triaxial_quick EXIT 0 CLEAN ${out}
                      ARGS triaxial ${PROJECT_SOURCE_DIR}/data/examples/triaxial_quick.json --out ${out} --json
                      KEYS phi_peak_deg axial_strain_at_peak phi_residual_deg residual_window E50_Pa poisson_ratio
                           dilatancy_angle_deg porosity_after_preparation porosity_after_consolidation coordination
                           steps wall_time_s box_porosity_after_preparation box_porosity_after_consolidation
                      RANGE porosity_after_preparation=0.339:0.345 phi_peak_deg=20:70
                      FILES ${out}/history.csv ${out}/summary.json ${out}/q_axial.gp ${out}/volumetric_axial.gp
                            ${out}/consolidated.ckpt ${out}/consolidated_packing.txt
                      GOLDEN ${VOIDSPAN_GOLDEN_DIR}/triaxial_quick.json KIND triaxial EXAMPLE triaxial_quick
                      FILE_REGEX "${out}/history.csv=axial_strain,volumetric_strain,sigma1_Pa,sigma3_Pa,q_Pa,p_Pa,phi_mobilised_deg,porosity,box_porosity,coordination_raw,coordination_mechanical,inertial_number,unbalanced_force_ratio")
  endif()
endfunction()
function(voidspan_example_calibration stem file)
  voidspan_cli_test(calibrate_check_${stem} EXIT 0 ARGS check ${file} OUT "\"kind\": \"calibration\"")
endfunction()

set(out ${VOIDSPAN_TRIAXIAL_OUT}/quick)

# Bad input: exit 2 naming the field (file name = case name, the pointer is expected on stderr).
set(triaxial_bad_sigma3_zero "/consolidation/sigma3_Pa")
set(triaxial_bad_porosity_out_of_range "/preparation/target_porosity")
set(triaxial_bad_porosity_unreachable "/preparation/target_porosity.*densest")
set(triaxial_bad_inertial_number_dynamic "/shear/inertial_number.*allow_dynamic")
set(triaxial_bad_unknown_key "/shear/max_axial_strian.*did you mean.*max_axial_strain")
set(triaxial_bad_time_step_both "/time_step/safety_factor.*dt_s")
set(triaxial_bad_time_step_safety_above_one "/time_step/safety_factor")
foreach(name sigma3_zero porosity_out_of_range porosity_unreachable inertial_number_dynamic unknown_key
        time_step_both time_step_safety_above_one)
  voidspan_cli_test(triaxial_bad_${name} EXIT 2 ARGS triaxial ${VOIDSPAN_TRIAXIAL_CASES}/${name}.json
                    ERR "${triaxial_bad_${name}}")
endforeach()

# Packings from other codes (docs/triaxial.md "Packings from other codes"): a 60-cluster
# packing written by `voidspan triaxial --out` (consolidated_packing.txt) is sheared as it
# is; a cluster id gap, overlapping clusters and --seeds with one file exit 2.
voidspan_cli_test(triaxial_packing EXIT 0 ARGS triaxial ${VOIDSPAN_TRIAXIAL_CASES}/packing_60.json --json
                  OUT "packing .*packing_60.txt as it is: 60 clusters" RANGE phi_peak_deg=25:70 porosity_after_consolidation=0.3:0.5)
voidspan_cli_test(triaxial_bad_packing_id_gap EXIT 2 ARGS triaxial ${VOIDSPAN_TRIAXIAL_CASES}/packing_id_gap.json
                  ERR "/sample/packing/path.*id 2 is missing")
voidspan_cli_test(triaxial_bad_packing_overlap EXIT 2 ARGS triaxial ${VOIDSPAN_TRIAXIAL_CASES}/packing_overlap.json
                  ERR "/sample/packing/path.*lines 3 .cluster 0. and 4 .cluster 1. overlap by 0.5 ")
voidspan_cli_test(triaxial_bad_packing_seeds EXIT 2 ARGS triaxial ${VOIDSPAN_TRIAXIAL_CASES}/packing_60.json --seeds 2
                  ERR "/sample/packing.*--seeds")

# Calibration configs: a bad one exits 2 naming the field.
voidspan_cli_test(calibrate_bad_target EXIT 2 ARGS calibrate ${VOIDSPAN_TRIAXIAL_CASES}/calibrate_bad_target.json
                  ERR "/targets/phi_peak_degs.*did you mean.*phi_peak_deg")
voidspan_cli_test(calibrate_bad_packing EXIT 2 ARGS calibrate ${VOIDSPAN_TRIAXIAL_CASES}/calibrate_packing.json
                  ERR "/sample/packing: a calibration needs an independent packing per seed")

# One consolidated sample sheared again with another mu from the quick run's checkpoint
# (docs/triaxial.md "Shearing one sample again"): no preparation, a lower phi_peak.
file(READ ${PROJECT_SOURCE_DIR}/data/examples/triaxial_quick.json quick_json)
string(JSON quick_json SET "${quick_json}" material friction_coefficient "0.3")
string(JSON quick_json SET "${quick_json}" from_checkpoint "\"${out}/consolidated.ckpt\"")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/triaxial_reshear.json "${quick_json}")
voidspan_cli_test(triaxial_reshear EXIT 0 ARGS triaxial ${CMAKE_CURRENT_BINARY_DIR}/triaxial_reshear.json --json
                  OUT "restored the consolidated sample" RANGE phi_peak_deg=20:48)
set_tests_properties(triaxial_reshear PROPERTIES DEPENDS golden_triaxial_quick)
