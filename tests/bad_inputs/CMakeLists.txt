# The bad-input catalogue: every malformed or inconsistent file the readers, the validators and
# the planner refuse, with the exact message (catalogue.tsv; docs/hardening.md).
add_aatsipp_test(test_bad_inputs SOURCES test_BadInputs.cpp LIBS ompl_aatsipp::io ompl_aatsipp::ompl_aatsipp)
target_compile_definitions(test_bad_inputs PRIVATE OMPL_AATSIPP_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
