# hal/simulated_arm/: the Arm backend of SITL: a simulated 6R eye-in-hand arm (kinematics, limits,
# the camera-twist resolver and its parameter file; docs/simulation.md, "Arm"). A Linux backend:
# it uses the standard library freely, as ArduPilot's SITL backends do, never the firmware image;
# no OpenCV (its parameter file is read with hal/posix's YAML reader), so every Linux build has it.
add_library(vservo_hal_simulated_arm STATIC
  src/arm_kinematics.cpp
  src/arm_parameters.cpp
  src/camera_velocity_resolver.cpp
  src/inverse_kinematics.cpp
  src/lockstep_arm.cpp
  src/simulated_arm.cpp)
add_library(vservo::hal_simulated_arm ALIAS vservo_hal_simulated_arm)
target_include_directories(vservo_hal_simulated_arm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_hal_simulated_arm PUBLIC vservo::common vservo::hal Eigen3::Eigen PRIVATE vservo::hal_posix)
vservo_warnings(vservo_hal_simulated_arm)
# The camera-twist integration resolves a 6×6 SVD four times per millisecond of simulated time; at
# -O0 fixed-size Eigen runs ~30x slower, so a Debug (ASan + UBSan) build still optimises lightly.
target_compile_options(vservo_hal_simulated_arm PRIVATE $<$<CONFIG:Debug>:-O1>)
