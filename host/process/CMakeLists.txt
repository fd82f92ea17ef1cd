# host/process: the host tracker as a process over SocketCAN (vs-tracker, docs/hil.md): the
# SocketCAN controller connection (lockstep and free-running), the tracker's settings file, its
# display and recording. Real images only: it never reaches the simulation (vs-sim --can runs the
# simulated camera over the same connection).
find_package(OpenCV 4 REQUIRED COMPONENTS videoio highgui)
add_library(vservo_process STATIC
  src/frame_display.cpp
  src/socketcan_connection.cpp
  src/tracker_settings.cpp)
add_library(vservo::process ALIAS vservo_process)
target_include_directories(vservo_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_process PUBLIC vservo::runner vservo::measurement vservo::source vservo::hal_linux vservo::hal_posix
  opencv_videoio opencv_highgui)
vservo_warnings(vservo_process)

add_executable(vs-tracker tools/vs_tracker.cpp)
target_link_libraries(vs-tracker PRIVATE vservo::process vservo::hal_posix)
vservo_warnings(vs-tracker)
