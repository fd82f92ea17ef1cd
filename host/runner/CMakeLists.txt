# host/runner: the run loop of every host — image source → measurement → controller link, the
# controller's step waited for through a ControllerConnection — with its settings, records, log,
# summary, plots and pose overlay.
find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
add_library(vservo_runner STATIC
  src/run_log.cpp
  src/run_loop.cpp
  src/run_outputs.cpp
  src/run_plots.cpp
  src/pose_overlay.cpp
  src/run_summary.cpp
  src/servo_settings.cpp
  src/servo_settings_sender.cpp)
add_library(vservo::runner ALIAS vservo_runner)
target_include_directories(vservo_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_runner PUBLIC vservo::measurement vservo::source vservo::link vservo::core vservo::host
  vservo::plot vservo::tracker opencv_imgcodecs opencv_imgproc opencv_videoio)
vservo_warnings(vservo_runner)
