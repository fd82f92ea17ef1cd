# Tests of sim/scene/: the renderer's geometry, the objects and their .cao text, the sequences.
vservo_add_test(scene_renderer_test scene_renderer_test.cpp LABEL unit LIBS vservo::sim_scene)
vservo_add_test(scene_models_test scene_models_test.cpp LABEL unit LIBS vservo::sim_scene)
vservo_add_test(scene_appearance_test scene_appearance_test.cpp LABEL unit LIBS vservo::sim_scene)
vservo_add_test(scene_sequence_test scene_sequence_test.cpp LABEL sim LIBS vservo::sim_scene)

# The three sequences of the tracker's accuracy tests, generated once into the build tree
# (${CMAKE_BINARY_DIR}/sequences/<object>); their tests declare FIXTURES_REQUIRED tracker_sequences.
add_test(NAME make_tracker_sequences
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:vs-make-sequence> -DOUT=${CMAKE_BINARY_DIR}/sequences
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_tracker_sequences.cmake)
set_tests_properties(make_tracker_sequences PROPERTIES FIXTURES_SETUP tracker_sequences LABELS sim TIMEOUT 600)

# The tool as a user runs it.
add_test(NAME vs_make_sequence_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vs_make_sequence_cli_test.py ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(vs_make_sequence_cli PROPERTIES LABELS tools)
