# The command line, run as a user would: each case checks the exit code and
# what the program prints (tests/cli/expect.cmake).
function(prehend_cli_test name expected_code pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:prehend> "-DARGS=${ARGN}"
                   -DEXPECTED_CODE=${expected_code} "-DPATTERN=${pattern}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
endfunction()

prehend_cli_test(version 0 "^prehend [0-9]+\\.[0-9]+\\.[0-9]+" --version)
prehend_cli_test(help 0 "Subcommands:.*body.*ik" --help)
prehend_cli_test(no_subcommand 2 "A subcommand is required")
prehend_cli_test(unknown_option 2 "--bogus" body --bogus)
prehend_cli_test(body_table 0 "50 joints, 78 DOFs \\(arm chain 7 DOFs, hand 23 DOFs with the wrist\\).*r_carpal_distal_interphalangeal_2 .*flexion \\[-10, 90\\] coupled" body)
prehend_cli_test(body_json 0 "\"dof_count\": 78.*\"name\": \"r_metacarpophalangeal_2.abduction\"" body --json)
prehend_cli_test(body_small_woman 0 "\"stature\": 1.52,.*\"hand_length\": 0.165" body --stature 152cm --hand-length 165mm --hand-breadth 0.069 --json)
prehend_cli_test(body_tall_man 0 "stature 1.870 m, hand length 0.205 m" body --stature 1.87 --hand-length 0.205)
prehend_cli_test(body_stature_5m 2 "error: stature 5.000 m is outside the supported range 1.200 m to 2.300 m" body --stature 5)
prehend_cli_test(body_negative_hand 2 "error: hand length must be positive, got '-0.1'" body --hand-length=-0.1)
prehend_cli_test(body_wrong_unit 2 "error: expected a length, got '70kg' \\(kg is a unit of mass\\)" body --stature 70kg)
prehend_cli_test(ik_reach 0 "full pose.*: converged in" ik --target=-0.25,1.1,0.35 --rotation=-90,0,0)
prehend_cli_test(ik_json 0 "\"status\": \"converged\"" ik --target=-0.25,1.1,0.35 --json)
prehend_cli_test(ik_transpose 0 "Jacobian transpose, position only.*converged" ik --target=-0.25,1.1,0.35 --method transpose)
prehend_cli_test(ik_unreachable 1 "unreachable after .* \\(residual 1\\.[0-9]+ m" ik --target=-0.2,1.0,2.4 --rotation=-90,0,0)
prehend_cli_test(ik_bad_target 2 "error: --target needs three comma-separated values, got '1,2'" ik --target 1,2)

# Examples run as tests.
add_test(NAME example.reach_population
         COMMAND bash ${PROJECT_SOURCE_DIR}/examples/reach_population.sh $<TARGET_FILE:prehend>)
set_tests_properties(example.reach_population PROPERTIES
                     PASS_REGULAR_EXPRESSION "stature 1.87 m.*converged"
                     FAIL_REGULAR_EXPRESSION "unreachable|iteration limit|error")

# Scenes.
set(KITCHEN ${PROJECT_SOURCE_DIR}/assets/scenes/kitchen.xml)
prehend_cli_test(scene_validate 0 "kitchen.xml: ok \\(7 objects, 1 humans\\)" scene validate ${KITCHEN})
prehend_cli_test(scene_info 0 "glass +mesh .*glass.obj \\(2432 triangles\\).*part body +cylinder" scene info ${KITCHEN})
prehend_cli_test(scene_info_json 0 "\"name\": \"glass\",.*\"triangles\": 2432.*\"parts\": \\[.*\"name\": \"body\".*\"humans\": \\[.*\"name\": \"alice\"" scene info ${KITCHEN} --json)
prehend_cli_test(scene_missing_file 2 "error: .*nope.xml: cannot open the scene file" scene validate nope.xml)
prehend_cli_test(scene_bad 2 "error: .*bad_part.xml:4: part 'handle' of object 'mug' reaches 60.0 mm outside" scene validate ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_part.xml)

# The scenes of the asset library are valid against the published schema.
find_program(XMLLINT xmllint)
if(XMLLINT)
  file(GLOB PREHEND_SCENES ${PROJECT_SOURCE_DIR}/assets/scenes/*.xml)
  add_test(NAME schema.scenes COMMAND ${XMLLINT} --noout --schema ${PROJECT_SOURCE_DIR}/plans/schema/scene.xsd ${PREHEND_SCENES})
endif()

# Plans.
set(EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
prehend_cli_test(validate_plan 0 "take_glass.xml: ok \\(1 top-level steps, scene .*kitchen.xml, human alice\\)" validate ${EXAMPLES}/take_glass.xml)
prehend_cli_test(run_take_glass 0 "success after .*grasp: right hand, medium-wrap on 'glass' part 'body': fingers touching \\[1,2,3,4,5\\].*wrote .*report.json" run ${EXAMPLES}/take_glass.xml --out ${CMAKE_CURRENT_BINARY_DIR}/out_take_glass)
prehend_cli_test(run_unreachable 1 "FAILED.*failure: .*glass_far_away.xml:4: plan/take\\[glass\\]/reach: cannot reach: part 'body' of 'glass' is out of reach \\(1\\.[0-9]+ m beyond the arm.s reach\\)" run ${EXAMPLES}/failing/glass_far_away.xml --out ${CMAKE_CURRENT_BINARY_DIR}/out_far)
prehend_cli_test(run_bad_plan 2 "error: .*bad_plan.xml:5: no object 'cup' in the scene" run ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_plan.xml --out ${CMAKE_CURRENT_BINARY_DIR}/out_bad)
prehend_cli_test(schema_plan 0 "<xs:complexType name=\"take\">" schema plan)
# A bad plan writes nothing.
add_test(NAME cli.run_bad_plan_writes_nothing
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/out_bad_check)
add_test(NAME cli.run_bad_plan_writes_nothing_check
         COMMAND sh -c "$<TARGET_FILE:prehend> run ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_plan.xml --out ${CMAKE_CURRENT_BINARY_DIR}/out_bad_check; test $? -eq 2 && test ! -e ${CMAKE_CURRENT_BINARY_DIR}/out_bad_check")
set_tests_properties(cli.run_bad_plan_writes_nothing_check PROPERTIES DEPENDS cli.run_bad_plan_writes_nothing)
if(XMLLINT)
  file(GLOB PREHEND_PLANS ${PROJECT_SOURCE_DIR}/examples/*.xml ${PROJECT_SOURCE_DIR}/examples/failing/glass_far_away.xml)
  add_test(NAME schema.plans COMMAND ${XMLLINT} --noout --schema ${PROJECT_SOURCE_DIR}/plans/schema/plan.xsd ${PREHEND_PLANS})
endif()

# Grasp quality of contact files.
prehend_cli_test(evaluate_cube 0 "\"force_closure\":true,\"epsilon\":0.44721359" evaluate ${PROJECT_SOURCE_DIR}/examples/contacts/cube_frictionless.json)
prehend_cli_test(evaluate_antipodal 0 "\"force_closure\":false,\"epsilon\":0.0" evaluate ${PROJECT_SOURCE_DIR}/examples/contacts/antipodal.json)
prehend_cli_test(evaluate_soft_pinch 0 "\"force_closure\":true" evaluate ${PROJECT_SOURCE_DIR}/examples/contacts/pinch_soft.json)
# Two flat palms (410 N each, mu 0.5) hold at most 2 mu F = 410 N; two
# fingertips pinching 20 kg hold 66 N of its 196 N, though force-closed.
prehend_cli_test(evaluate_palms_box 0 "\"holds\":true,\"weight_held\":true,\"weight_N\":49.05[0-9]*,\"capacity_N\":410.0," evaluate ${PROJECT_SOURCE_DIR}/examples/contacts/palms_box.json)
prehend_cli_test(evaluate_heavy_pinch 0 "\"force_closure\":true.*would slip: the 2 contacts on 'the object' can hold at most 66 N of the 196 N it weighs" evaluate ${PROJECT_SOURCE_DIR}/examples/contacts/pinch_heavy.json)
# Two flat palms on a box as soft pads (from the scenario position_step_box_both_hands):
# qhull's whole hull (option Qt) finds them flat; joggled, and with the search's epsilon, they are force closure.
prehend_cli_test(evaluate_two_palms_soft 0 "\"force_closure\":true,\"epsilon\":0.05143[0-9]*,\"volume\":0.0297" evaluate ${PROJECT_SOURCE_DIR}/examples/contacts/two_palms_box_soft.json)
# A field of the wrong type is bad input (exit 2, named), not an internal error.
prehend_cli_test(evaluate_mu_text 2 "contacts_mu_text.json: mu must be a number" evaluate ${CMAKE_CURRENT_SOURCE_DIR}/data/contacts_mu_text.json)
prehend_cli_test(evaluate_missing 2 "error: .*nope.json: cannot open the contacts file" evaluate nope.json)

# Outputs of the take-the-glass run (cli.run_take_glass writes them): the
# .glb passes the Khronos glTF validator; render and export work again from
# the saved run.
set(GLASS_OUT ${CMAKE_CURRENT_BINARY_DIR}/out_take_glass)
set_tests_properties(cli.run_take_glass PROPERTIES FIXTURES_SETUP glass_run)
find_program(NODE node)
if(NODE AND EXISTS ${PROJECT_SOURCE_DIR}/tools/gltf-validator/node_modules/gltf-validator)
  add_test(NAME gltf.validator_take_glass
           COMMAND ${NODE} ${PROJECT_SOURCE_DIR}/tools/gltf-validator/validate.mjs ${GLASS_OUT}/animation.glb)
  set_tests_properties(gltf.validator_take_glass PROPERTIES FIXTURES_REQUIRED glass_run
                       PASS_REGULAR_EXPRESSION "animation.glb: 0 errors, .* 1 animations, skinned \\(up to 4 influences\\)")
else()
  message(WARNING "node or the glTF validator is missing (run scripts/install-deps.sh): the .glb is not validated")
endif()
function(prehend_glass_test name expected_code pattern)
  prehend_cli_test(${name} ${expected_code} "${pattern}" ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED glass_run)
endfunction()
prehend_glass_test(render_saved_run 0 "wrote [0-9]+ frames \\(64x48, 30 fps\\)" render ${GLASS_OUT} --frames --size 64x48)
prehend_glass_test(render_nothing_asked 2 "error: render: say what to render: --frames and/or --video" render ${GLASS_OUT})
prehend_glass_test(export_bvh_rig 0 "wrote .*animation.bvh" export ${GLASS_OUT} --format bvh --naming rig)
prehend_glass_test(export_fbx_csv 0 "wrote .*animation.fbx.*wrote .*tracks.csv" export ${GLASS_OUT} --format fbx --format csv)
prehend_cli_test(export_no_run 2 "error: .*run.prehend: no saved run here" export ${CMAKE_CURRENT_BINARY_DIR} --format glb)
prehend_cli_test(export_bad_naming 2 "--naming: .*not in" export ${GLASS_OUT} --format bvh --naming maya)

# A small sweep: two hands, two products.
prehend_cli_test(sweep_small 0 "hand \\(mm\\) +product.*170 +cylinder_60 .*200 +prism_75 .*wrote .*sweep.csv, .*sweep.svg and 4 scenes" sweep --out ${CMAKE_CURRENT_BINARY_DIR}/out_sweep --hand-length 0.17 --hand-length 0.20 --product cylinder:60 --product prism:75)
prehend_cli_test(sweep_bad_product 2 "error: --product must be cylinder:MM, prism:MM \\(5 .. 400 mm\\) or paper, got 'cone:50'" sweep --out ${CMAKE_CURRENT_BINARY_DIR}/out_sweep_bad --product cone:50)

# Grasp posture from point pairs (paper 002 §4): success on the glass, and a bad finger.
prehend_cli_test(posture_glass 0 "glass: success \\(finger 2 on its target.*force closure.*holds its 2.45 N.*wrote .*posture.json" posture
  --scene ${PROJECT_SOURCE_DIR}/assets/scenes/kitchen.xml --object glass --palm-target=-0.2135,0.96,0.30
  --finger index --finger-target=-0.151,0.98,0.3168 --out ${CMAKE_CURRENT_BINARY_DIR}/out_posture)
prehend_cli_test(posture_bad_finger 2 "unknown finger 'toe'" posture
  --scene ${PROJECT_SOURCE_DIR}/assets/scenes/kitchen.xml --object glass --palm-target=-0.2135,0.96,0.30
  --finger toe --finger-target=-0.151,0.98,0.3168)
prehend_cli_test(taxonomy_lists_types 0 "medium-wrap \\(cylindrical\\) +power +prismatic +palm.*button-press" taxonomy)

# Glove grasp analysis (docs/glove-analysis.md): a recorded medium wrap on a can, and a broken recording.
prehend_cli_test(analyze_can 0 "medium-wrap grasp of 'can' part 'whole' \\(power, prehensile.*rule: palm opposition" analyze
  ${PROJECT_SOURCE_DIR}/tests/data/glove/medium_wrap_can.csv --scene ${PROJECT_SOURCE_DIR}/tests/data/glove/can_scene.xml
  --object can --calibration ${PROJECT_SOURCE_DIR}/tests/data/glove/calibration.csv --out ${CMAKE_CURRENT_BINARY_DIR}/out_analyze)
prehend_cli_test(analyze_missing 2 "error: .*nope.csv" analyze nope.csv --scene ${PROJECT_SOURCE_DIR}/tests/data/glove/can_scene.xml
  --object can --out ${CMAKE_CURRENT_BINARY_DIR}/out_analyze_missing)
