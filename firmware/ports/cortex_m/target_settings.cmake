# Compile settings of every translation unit of a Cortex-M build, included by the top-level
# CMakeLists.txt before any target is defined: Eigen's memory layout must be the same in every
# object of an image (a different alignment of one fixed-size type in two objects would be an ODR
# violation), and the stack analysis needs the figures of every function.
#
# Eigen, stated rather than left to its guesses (vservo::common adds EIGEN_NO_MALLOC and
# EIGEN_ALLOCA=__builtin_alloca everywhere):
#  - EIGEN_MAX_ALIGN_BYTES=8, EIGEN_MAX_STATIC_ALIGN_BYTES=8: ARMv7-M has no SIMD unit Eigen
#    vectorises for (no NEON; Helium is ARMv8.1-M) and needs at most 8-byte alignment (double,
#    LDRD/VLDR). Eigen's default of 16 would only pad fixed-size objects and stack frames.
#  - EIGEN_DONT_VECTORIZE: the same fact, stated to Eigen's packet math.
add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=8 EIGEN_MAX_STATIC_ALIGN_BYTES=8 EIGEN_DONT_VECTORIZE)
# The message catalogue's comments are the host's (the DBC export); no image reads them
# (common/include/vservo/protocol/catalogue_prose.hpp).
add_compile_definitions(VSERVO_CATALOGUE_WITHOUT_PROSE)
# -fstack-usage: a .su file per object with each function's frame; -fcallgraph-info=su: a .ci call
# graph (VCG) per object carrying the same figures, from which tools/stack_budget.py finds the
# deepest path. No threads, no reentrancy: function-local statics need no guards.
add_compile_options(-fstack-usage -fcallgraph-info=su -fno-threadsafe-statics)
