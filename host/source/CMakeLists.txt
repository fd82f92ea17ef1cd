# host/source: where the host's images come from — the ImageSource interface and the real sources
# (image files, video, camera through OpenCV's VideoCapture). The simulated camera is in sim/.
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs videoio)
add_library(vservo_source STATIC src/image_sequence_pattern.cpp src/video_source.cpp)
add_library(vservo::source ALIAS vservo_source)
target_include_directories(vservo_source PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_source PUBLIC vservo::common opencv_core opencv_imgcodecs opencv_imgproc opencv_videoio)
vservo_warnings(vservo_source)
