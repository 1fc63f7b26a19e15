# The shipped photoreal split (tests/photoreal/data, rendered by tools/make_photoreal.sh --small):
# its annotations agree with the models, masks and depth maps (tools/photoreal/check_split.py,
# python3 + numpy, no Blender), a half-pixel slip of cx is caught, and the shipped models are the
# ones tools/photoreal/make_objects.py writes today.
set(ppc_photoreal_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(ppc_photoreal_tools ${PROJECT_SOURCE_DIR}/tools/photoreal)
add_test(NAME photoreal/check_split
  COMMAND /usr/bin/python3 ${ppc_photoreal_tools}/check_split.py --dataset ${ppc_photoreal_data}
          --split test_photoreal)
add_test(NAME photoreal/check_split_detects_shift
  COMMAND /usr/bin/python3 ${ppc_photoreal_tools}/check_split.py --dataset ${ppc_photoreal_data}
          --split test_photoreal --perturb-cx 0.5)
set_tests_properties(photoreal/check_split_detects_shift PROPERTIES WILL_FAIL TRUE)
add_test(NAME photoreal/models_current
  COMMAND bash -c "/usr/bin/python3 ${ppc_photoreal_tools}/make_objects.py --out models >/dev/null && diff -r models ${ppc_photoreal_data}/models"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# ppc reads the split: the ground truth as results scores 100 % on every recall of every object.
add_test(NAME photoreal/score_gt
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/score_gt_test.sh $<TARGET_FILE:ppc_eval>
          ${ppc_photoreal_data} ${ppc_photoreal_tools}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# tools/photoreal/merge_splits.py: several seeds' splits as one test set.
add_test(NAME photoreal/merge_splits
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/merge_splits_test.sh ${ppc_photoreal_data} ${ppc_photoreal_tools}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# tools/domain_gap.sh without critics on a copy of the split: its Phong twin (ppc_datagen --like)
# passes check_split.py, the proposals agree, the oracle reaches 100 on both splits.
add_test(NAME photoreal/domain_gap
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/domain_gap_test.sh ${PROJECT_BINARY_DIR} ${ppc_photoreal_data}
          ${PROJECT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
