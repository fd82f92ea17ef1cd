# sim/sil: the one-process closed loop. vservo_scenario reads scenario files; vservo_sil is the
# simulated tracker, the runner, its log, summary and plots, linking the real controller
# application with the simulated world.
add_library(vservo_scenario STATIC
  src/field_reader.cpp
  src/scenario.cpp
  src/scenario_file.cpp)
add_library(vservo::scenario ALIAS vservo_scenario)
target_include_directories(vservo_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_scenario PUBLIC vservo::host opencv_core)
vservo_warnings(vservo_scenario)

add_library(vservo_sil STATIC
  src/closed_loop.cpp
  src/run_log.cpp
  src/run_plots.cpp
  src/run_summary.cpp
  src/scenario_arm.cpp
  src/scenario_settings.cpp
  src/simulated_tracker.cpp)
add_library(vservo::sil ALIAS vservo_sil)
target_link_libraries(vservo_sil PUBLIC vservo::scenario vservo::app vservo::host vservo::sim vservo::hal_simulated_arm
  vservo::sim_planar vservo::plot opencv_imgcodecs)
vservo_warnings(vservo_sil)
