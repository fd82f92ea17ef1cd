# firmware/: the controller. core/ is pure computation (no heap, no exceptions, fixed-size Eigen,
# templated on the scalar type); the application loop and the ports come with the CAN/HAL work.
add_subdirectory(core)
add_subdirectory(app)
