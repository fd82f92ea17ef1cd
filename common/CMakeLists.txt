# common/: what the firmware and the host share. Header-only templates over the scalar type.
add_library(vservo_common INTERFACE)
add_library(vservo::common ALIAS vservo_common)
target_include_directories(vservo_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vservo_common INTERFACE Eigen3::Eigen)
# Eigen as the firmware uses it, stated rather than left to the platform's defaults:
#  - EIGEN_NO_MALLOC: any heap use by Eigen is an assertion failure wherever assertions are on
#    (the link-time ban of the target image is the proof; this catches it early on the host);
#  - EIGEN_ALLOCA: temporaries of dynamic size would go on the stack, not the heap; vservo has
#    none (fixed sizes only), and bare-metal newlib would otherwise give Eigen no alloca at all.
target_compile_definitions(vservo_common INTERFACE EIGEN_NO_MALLOC EIGEN_ALLOCA=__builtin_alloca)
