# host/process: the host tracker as a process over SocketCAN (issue 5, docs/hil.md): image
# sources, the measuring loop, vs-tracker. It renders with the simulated camera of sim/sil when no
# real source is given, so it links the simulation too.
find_package(OpenCV 4 REQUIRED COMPONENTS videoio highgui)
add_library(vservo_process STATIC
  src/image_source.cpp
  src/tracker_process.cpp)
add_library(vservo::process ALIAS vservo_process)
target_include_directories(vservo_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_process PUBLIC vservo::sil vservo::hal_linux opencv_videoio opencv_highgui)
vservo_warnings(vservo_process)

add_executable(vs-tracker tools/vs_tracker.cpp)
target_link_libraries(vs-tracker PRIVATE vservo::process)
vservo_warnings(vs-tracker)
