# CLI tests of `voidspan design` / `voidspan check` on design configs, through the real
# executable: the runner of design examples, the outputs of --out, the --json document,
# sweeps, and invalid input (exit 2, the message names the field). Included from
# CMakeLists.txt.
set(D ${CMAKE_CURRENT_BINARY_DIR}/design_out)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
set(paper ${PROJECT_SOURCE_DIR}/data/examples/paper_sinkhole_design.json)

# voidspan_patched_example(VAR name example field=value ...): writes the example
# data/examples/<example>.json with each slash-separated field set to its value as
# build/.../generated/<name>.json (at configure time) and sets VAR to its path.
function(voidspan_patched_example var name example)
  file(READ ${PROJECT_SOURCE_DIR}/data/examples/${example}.json j)
  foreach(kv ${ARGN})
    string(FIND "${kv}" "=" eq)
    string(SUBSTRING "${kv}" 0 ${eq} field)
    math(EXPR eq "${eq} + 1")
    string(SUBSTRING "${kv}" ${eq} -1 value)
    string(REPLACE "/" ";" path "${field}")
    string(JSON j SET "${j}" ${path} "${value}")
  endforeach()
  set(f ${CMAKE_CURRENT_BINARY_DIR}/generated/${name}.json)
  file(WRITE ${f} "${j}")
  set(${var} ${f} PARENT_SCOPE)
endfunction()

# Keys the --json document of one method must hold (issue 2 section 2).
set(result_keys q_kPa q0_kPa sag_m T_H_kN_per_m edge_angle_deg T_max_kN_per_m T_anchor_kN_per_m
    strain_max strain_centre strain_anchor edge_displacement_left_m edge_displacement_right_m
    surface_settlement_m status checks assumptions inputs/fill/height_m)
foreach(side left right)
  foreach(k regime mobilised_length_m free_end_displacement_m pullout_safety_factor)
    list(APPEND result_keys ${side}/${k})
  endforeach()
endforeach()

# The runner of "kind": "design" examples (examples.cmake calls it for every one): the
# example validates with `check`, and runs with all its outputs, its --json result
# holding the numbers of its golden file tests/regression/golden/<stem>.json.
function(voidspan_example_design stem file)
  set(o ${D}/example_${stem})
  voidspan_cli_test(golden_${stem} EXIT 0 CLEAN ${o} ARGS design ${file} --out ${o} --json
                    KEYS voidspan_version inputs/kind
                    FILES ${o}/result.json ${o}/resolved_config.json ${o}/report.md
                    GOLDEN ${VOIDSPAN_GOLDEN_DIR}/${stem}.json KIND design EXAMPLE ${stem} LABEL regression)
  voidspan_cli_test(design_check_${stem} EXIT 0 ARGS check ${file} OUT "\"kind\": \"design\"" "\"voidspan_version\"")
endfunction()

# The bundled example: every output file, the keys of --json, the reference sag of
# analytical-methods.md section 9 (f = 0.209529 m) and the infinite right anchorage as null.
set(o ${D}/paper)
voidspan_cli_test(design_paper_outputs EXIT 0 CLEAN ${o} ARGS design ${paper} --out ${o} --json
                  KEYS ${result_keys}
                  RANGE sag_m=0.2094:0.2096 T_max_kN_per_m=17.43:17.46 strain_max=0.01585:0.01587
                  EQUAL status=ok method=briancon_villard left/regime=elasto-plastic
                        right/pullout_safety_factor_note=infinite right/pullout_safety_factor= inputs/anchorage/right_length_m=
                  FILES ${o}/result.json ${o}/resolved_config.json ${o}/report.md
                        ${o}/profile_briancon_villard.csv ${o}/profile_briancon_villard.gp
                        ${o}/profile_briancon_villard.svg ${o}/profile_briancon_villard.png
                  FILE_REGEX "${o}/profile_briancon_villard.csv=^x_m,strain,tension_kN_per_m,horizontal_displacement_m,sag_m"
                             "${o}/resolved_config.json=\"voidspan_version\": \"[0-9]"
                             "${o}/report.md=### Checks.*rupture_uls.*## Files"
                             "${o}/report.md=### Assumptions and switches used..- method")
voidspan_cli_test(design_paper_summary EXIT 0 ARGS design ${paper} OUT "sag_m +0.2095" "status +ok" "left.regime +elasto-plastic")
voidspan_cli_test(design_all_methods EXIT 0 CLEAN ${D}/all
                  ARGS design ${PROJECT_SOURCE_DIR}/data/examples/all_methods_design.json --json --out ${D}/all
                  FILES ${D}/all/profile_compare.svg ${D}/all/profile_giroud.csv ${D}/all/profile_rafael_inverse.png
                  KEYS briancon_villard/sag_m fixed_ends/sag_m giroud/sag_m bs8006/sag_m inputs/method
                  EQUAL method=all rafael_inverse/status=ok
                  RANGE fixed_ends/T_max_kN_per_m=21.1:21.2 rafael_inverse/required_stiffness_kN_per_m=9650:9670)
voidspan_cli_test(design_without_gnuplot EXIT 0 CLEAN ${D}/no_gnuplot ENV VOIDSPAN_GNUPLOT=/nonexistent/gnuplot
                  ARGS design ${paper} --out ${D}/no_gnuplot ERR "warning: gnuplot not found"
                  FILES ${D}/no_gnuplot/result.json ${D}/no_gnuplot/report.md ${D}/no_gnuplot/profile_briancon_villard.csv
                  ABSENT ${D}/no_gnuplot/profile_briancon_villard.svg ${D}/no_gnuplot/profile_briancon_villard.png)
voidspan_cli_test(design_out_not_writable EXIT 1 ARGS design ${paper} --out /dev/null/out ERR "cannot create the output folder")

# Anchorage failure is a result, not an input error: exit 0, status in the output, a warning.
voidspan_cli_test(design_anchorage_failure EXIT 0 ARGS design ${BAD}/anchorage_too_short.json --json
                  EQUAL status=anchorage_failure left/regime=sliding sag_m= sag_m_note=not\ applicable ERR "warning: briancon_villard: anchorage_failure")

# Issue 15 finding 6: a design without a solution fails visibly: status no_solution (exit 0,
# it is a result, with a warning), null state outputs noted "no solution", and checks
# kept with no value that do not pass. J = 200 kN/m, L = 6 m, H = 3 m, q = 88 kPa.
voidspan_cli_test(design_giroud_no_solution EXIT 0 CLEAN ${D}/no_solution
                  ARGS design ${BAD}/giroud_no_solution.json --json --out ${D}/no_solution
                  ERR "warning: giroud: no_solution: no self-consistent arc"
                  EQUAL status=no_solution q_kPa=88.0 T_max_kN_per_m= "T_max_kN_per_m_note=no solution" sag_m=
                        "strain_max_note=no solution" checks/0/name=rupture_uls checks/0/passed=OFF checks/0/value=
                        "checks/0/value_note=no solution" checks/2/name=strain_sls checks/2/passed=OFF
                        checks/3/name=settlement_sls checks/3/passed=OFF
                  FILES ${D}/no_solution/report.md ABSENT ${D}/no_solution/profile_giroud.csv
                  FILE_REGEX "${D}/no_solution/report.md=Status: \\*\\*no_solution\\*\\*.*rupture_uls.*FAIL")
voidspan_cli_test(design_giroud_no_solution_summary EXIT 0 ARGS design ${BAD}/giroud_no_solution.json
                  OUT "status +no_solution" "T_max_kN_per_m +-" "check giroud/rupture_uls: FAIL")
# Finding 2: H = 2.6 m, Ce = 1.087, L = 1.04 m: the bulked soil fills the sag. d_s is 0 with
# a note, the raw balance stays negative, and the settlement checks use the 0.
voidspan_cli_test(design_settlement_heave EXIT 0 CLEAN ${D}/heave ARGS design ${BAD}/settlement_heave.json --json --out ${D}/heave
                  EQUAL status=ok surface_settlement_m=0.0 settlement_plane_parabolic_m=0.0 checks/2/name=settlement_sls
                        checks/2/value=0.0 checks/2/passed=ON checks/3/name=settlement_ratio_sls checks/3/value=0.0
                  RANGE surface_settlement_raw_m=-0.2485:-0.2483
                  OUT "\"surface_settlement_m_note\": \"the expansion of the collapsed soil fills the sag"
                  FILE_REGEX "${D}/heave/report.md=Surface settlement: the expansion of the collapsed soil fills the sag")
# Finding 7: outputs a method does not compute are null with a note, not 0: BS 8006's
# T_H, lengths and Ce settlement rules; K without arching; T_p and the capstan friction
# outside Briançon-Villard. A circular cavity under fixed ends states the strip convention.
voidspan_cli_test(design_bs8006_not_applicable EXIT 0 ARGS design ${PROJECT_SOURCE_DIR}/data/examples/bs8006_uls_design.json --json
                  EQUAL K= "K_note=not applicable" T_H_kN_per_m= "T_H_kN_per_m_note=not applicable" arc_length_m=
                        "arc_length_m_note=not applicable" "unstretched_length_m_note=not applicable"
                        "settlement_plane_parabolic_m_note=not applicable" "settlement_axisym_parabolic_m_note=not applicable"
                        "settlement_plane_uniform_m_note=not applicable" "T_p_kN_per_m_note=not applicable"
                        "edge_friction_coefficient_note=not applicable"
                  RANGE surface_settlement_m=0.0001:10 edge_angle_deg=1:89)
voidspan_patched_example(circular_fe circular_fixed_ends circular_cavity_design "method=\"fixed_ends\"")
voidspan_cli_test(design_circular_fixed_ends EXIT 0 ARGS design ${circular_fe} --json EQUAL method=fixed_ends
                  OUT "circular cavity: axisymmetric Terzaghi load, membrane solved with the plane-strain strip parabola over the diameter D")

# Design charts.
set(o ${D}/sweep)
voidspan_cli_test(sweep_two_parameters EXIT 0 CLEAN ${o}
                  ARGS design ${paper} --out ${o} --json --sweep cavity.width_m=1:4:20 --sweep fill.height_m=0.3:1:5
                  EQUAL points=100 designs=100
                  FILES ${o}/sweep.csv ${o}/resolved_config.json ${o}/chart_sag_m.svg ${o}/chart_sag_m.png
                        ${o}/chart_T_max_kN_per_m.svg ${o}/chart_strain_max.png ${o}/chart_surface_settlement_m.gp
                  FILE_REGEX "${o}/sweep.csv=^cavity.width_m,fill.height_m,method,status,left_regime,right_regime,")
voidspan_cli_test(sweep_all_methods EXIT 0 CLEAN ${D}/sweep_all
                  ARGS design ${PROJECT_SOURCE_DIR}/data/examples/all_methods_design.json --out ${D}/sweep_all
                       --sweep sheet.stiffness_kN_per_m=200:5000:12 --chart T_max_kN_per_m
                  OUT "sweep: 60 designs"
                  FILES ${D}/sweep_all/chart_T_max_kN_per_m_briancon_villard.svg ${D}/sweep_all/chart_T_max_kN_per_m_giroud.png)
voidspan_cli_test(sweep_unknown_param EXIT 2 CLEAN ${D}/sweep_bad ARGS design ${paper} --out ${D}/sweep_bad --sweep cavity.widht_m=1:4:5
                  ERR "--sweep cavity.widht_m: is not a field of the config \\(did you mean cavity.width_m\\?\\)"
                  ABSENT ${D}/sweep_bad)
voidspan_cli_test(sweep_invalid_value EXIT 2 CLEAN ${D}/sweep_bad ARGS design ${paper} --out ${D}/sweep_bad
                  --sweep fill.friction_angle_deg=30:95:3
                  ERR "fill.friction_angle_deg=95" "/fill/friction_angle_deg: must be in \\(0, 90\\) deg, got 95"
                  ABSENT ${D}/sweep_bad)
voidspan_cli_test(sweep_bad_spec EXIT 2 ARGS design ${paper} --out ${D}/sweep_bad --sweep cavity.width_m=1:4
                  ERR "expected PARAM=LO:HI:N")
voidspan_cli_test(sweep_needs_out EXIT 2 ARGS design ${paper} --sweep cavity.width_m=1:4:3 ERR "--sweep needs --out")
voidspan_cli_test(sweep_bad_chart EXIT 2 ARGS design ${paper} --out ${D}/sweep_bad --sweep cavity.width_m=1:4:3 --chart sag
                  ERR "--chart sag: not an output column \\(did you mean sag_m\\?\\)")

# Help, version, command line.
voidspan_cli_test(cli_help EXIT 0 ARGS --help OUT "design" "check" "Exit codes")
voidspan_cli_test(cli_design_help EXIT 0 ARGS design --help OUT "--sweep" "--out" "--json" "result.json" "Exit codes")
voidspan_cli_test(cli_version EXIT 0 ARGS --version OUT "voidspan [0-9]+\\.[0-9]+\\.[0-9]+")
voidspan_cli_test(cli_unknown_option EXIT 2 ARGS design ${paper} --bogus)
voidspan_cli_test(cli_missing_file EXIT 2 ARGS design ${BAD}/no_such_file.json ERR "cannot open the file")
voidspan_cli_test(cli_scene_to_design EXIT 2 ARGS design ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good_two_spheres.json
                  ERR "/kind: must be \"design\" for the design command")

# Invalid design configs: `design` and `check` both exit 2 and name the field.
function(voidspan_bad_design name)
  foreach(cmd design check)
    voidspan_cli_test(${cmd}_bad_${name} EXIT 2 ARGS ${cmd} ${BAD}/${name}.json ERR ${ARGN})
  endforeach()
endfunction()
voidspan_bad_design(unknown_key "/colour: unknown key")
voidspan_bad_design(typo_did_you_mean "/fill/heigth_m: unknown key \\(did you mean \"height_m\"\\?\\)"
                    "/fill/height_m: is required")
voidspan_bad_design(wrong_type "/cavity/width_m: must be a number in m, got a string \"2\"")
voidspan_bad_design(negative_stiffness "/sheet/stiffness_kN_per_m: must be in \\(0, 1e\\+07\\] kN/m, got -1100")
voidspan_bad_design(angle_out_of_range "/fill/friction_angle_deg: must be in \\(0, 90\\) deg, got 95")
voidspan_bad_design(missing_required "4 errors" "/sheet: is required" "/interfaces/mobilisation_displacement_m: is required"
                    "/anchorage/right_length_m: is required .*null for an infinite anchorage")
voidspan_bad_design(bad_choice "/cavity/shape: .*got \"strp\" \\(did you mean \"strip\"\\?\\)"
                    "/arching/K: .*\\(did you mean \"rankine_active\"\\?\\)")
voidspan_bad_design(rafael_without_settlement "/checks/allowed_settlement_m: is required when /method is \"rafael_inverse\"")
voidspan_bad_design(several_errors "4 errors" "/fill/expansion_coefficient: must be in .1, 2.. got 0.9"
                    "/interfaces/lower_friction_angle_deg" "/anchorage/left_length_m: .*got 0" "/options/edge_friction")
voidspan_bad_design(malformed "malformed.json:3:1: malformed JSON")
voidspan_bad_design(empty "empty.json: file is empty")
voidspan_bad_design(huge_number "/fill/height_m: number 1e999 is out of range")
voidspan_bad_design(nan_literal "malformed JSON.*/fill/unit_weight_kN_per_m3")
voidspan_bad_design(not_an_object "a config must be a JSON object, got an array")
voidspan_bad_design(deep_nesting "nesting deeper than 32 levels")

# Issue 15 finding 1: a few zeros too many in a length took one design from milliseconds
# to minutes and gigabytes (its profiles had a point every 0.1 m). Such values are refused
# at once, naming the field, in every design example; each run is timed, process start
# included. The configs are the examples with one value changed, written at configure time.
function(voidspan_extreme_design name example field value)
  voidspan_patched_example(f extreme_${name} ${example} ${field}=${value})
  voidspan_cli_test(design_extreme_${name} EXIT 2 MAX_SECONDS 1 ARGS design ${f} ERR "/${field}: must be in \\(0, ")
endfunction()
foreach(v 1e7 1e8 1e12)
  voidspan_extreme_design(right_anchorage_${v} short_anchorage_sliding_design anchorage/right_length_m ${v})
endforeach()
foreach(f ${design_examples})
  get_filename_component(stem ${f} NAME_WE)
  voidspan_extreme_design(${stem}_cavity_9.2e18 ${stem} cavity/width_m 9.2e18)
  voidspan_extreme_design(${stem}_left_anchorage_1e9 ${stem} anchorage/left_length_m 1e9)
endforeach()
# At the largest values allowed, with the finest profile step, every method still
# designs within the limit: the profiles are bounded (analytical/profile.h).
voidspan_patched_example(largest extreme_largest_allowed all_methods_design cavity/width_m=1000
                         anchorage/left_length_m=10000 anchorage/right_length_m=10000 options/profile_step_m=0.001)
voidspan_cli_test(design_extreme_largest_allowed EXIT 0 MAX_SECONDS 1 ARGS design ${largest} --json
                  KEYS fixed_ends/sag_m giroud/sag_m bs8006/sag_m rafael_inverse/sag_m briancon_villard/status)
# A sweep into such values stops at the first one, naming the grid point; one over the
# whole allowed range stays bounded (no profile is drawn for a sweep).
voidspan_cli_test(sweep_extreme_value EXIT 2 MAX_SECONDS 1 CLEAN ${D}/sweep_extreme
                  ARGS design ${PROJECT_SOURCE_DIR}/data/examples/short_anchorage_sliding_design.json
                       --out ${D}/sweep_extreme --sweep anchorage.right_length_m=1:1e12:5
                  ERR "--sweep at anchorage.right_length_m=250000000000.75" "/anchorage/right_length_m: must be in"
                  ABSENT ${D}/sweep_extreme)
voidspan_cli_test(sweep_largest_allowed EXIT 0 MAX_SECONDS 5 CLEAN ${D}/sweep_largest ENV VOIDSPAN_GNUPLOT=/nonexistent/gnuplot
                  ARGS design ${largest} --out ${D}/sweep_largest --json
                       --sweep cavity.width_m=1:1000:40 --sweep anchorage.left_length_m=1:10000:5
                  EQUAL points=200 designs=1000)
