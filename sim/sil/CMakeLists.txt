# sim/sil: the simulated world of a scenario for the host's pipeline. vservo_scenario reads scenario
# files; vservo_sil is the simulated camera (an image source: a planar object, or a 3D model for
# pose scenarios), the object's motion, the in-process controller (a
# controller connection: the real controller application on a loopback bus with the simulated arm)
# and the one-process closed loop that joins them with the host's measurement and run loop; the basin
# benchmark's random starts, their verdicts, the forked workers that run them and its picture.
add_library(vservo_scenario STATIC
  src/scenario.cpp
  src/scenario_file.cpp)
add_library(vservo::scenario ALIAS vservo_scenario)
target_include_directories(vservo_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_scenario PUBLIC vservo::host vservo::measurement vservo::runner vservo::sim_scene opencv_core)
vservo_warnings(vservo_scenario)

add_library(vservo_sil STATIC
  src/basin_picture.cpp
  src/closed_loop.cpp
  src/controller_under_test.cpp
  src/forked_runs.cpp
  src/in_process_controller.cpp
  src/object_in_view.cpp
  src/object_motion.cpp
  src/scenario_arm.cpp
  src/scenario_camera.cpp
  src/scenario_measurement.cpp
  src/scenario_pictures.cpp
  src/simulated_camera.cpp
  src/simulated_model_camera.cpp
  src/start_distribution.cpp
  src/start_outcome.cpp
  src/telemetry_camera_pose.cpp)
add_library(vservo::sil ALIAS vservo_sil)
target_link_libraries(vservo_sil PUBLIC vservo::scenario vservo::app vservo::runner vservo::measurement vservo::source
  vservo::host vservo::sim vservo::hal_simulated_arm vservo::sim_planar vservo::sim_scene vservo::tracker vservo::plot opencv_imgcodecs opencv_imgproc)
vservo_warnings(vservo_sil)
