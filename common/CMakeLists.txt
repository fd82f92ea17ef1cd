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

# The bus's AES-128-CMAC (protocol/aes128_cmac.hpp) over Mbed TLS's AES. A native build links
# Debian's libmbedcrypto (libmbedtls-dev); a cross build compiles the same library's aes.c from
# Debian's source package, which scripts/setup.sh unpacks into /var/cache/vservo/mbedtls, with
# only AES configured (mbedtls/vservo_mbedtls_config.h). Either way no heap: the AES context is
# a plain struct inside Aes128Cmac.
if(CMAKE_CROSSCOMPILING)
  if(NOT VSERVO_MBEDTLS_SOURCE_DIR)
    file(GLOB vservo_mbedtls_candidates LIST_DIRECTORIES true /var/cache/vservo/mbedtls/mbedtls-*)
    list(SORT vservo_mbedtls_candidates)
    list(POP_BACK vservo_mbedtls_candidates vservo_mbedtls_found)
    set(VSERVO_MBEDTLS_SOURCE_DIR "${vservo_mbedtls_found}" CACHE PATH "Mbed TLS source tree (Debian's, from apt-get source)")
  endif()
  if(NOT EXISTS "${VSERVO_MBEDTLS_SOURCE_DIR}/library/aes.c")
    message(FATAL_ERROR "Mbed TLS source not found (VSERVO_MBEDTLS_SOURCE_DIR='${VSERVO_MBEDTLS_SOURCE_DIR}'): "
      "run scripts/setup.sh, which unpacks Debian's mbedtls source into /var/cache/vservo/mbedtls")
  endif()
  enable_language(C)
  add_library(vservo_mbedtls_aes STATIC
    ${VSERVO_MBEDTLS_SOURCE_DIR}/library/aes.c
    ${VSERVO_MBEDTLS_SOURCE_DIR}/library/platform_util.c)
  target_include_directories(vservo_mbedtls_aes SYSTEM PUBLIC
    ${VSERVO_MBEDTLS_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/mbedtls)
  target_compile_definitions(vservo_mbedtls_aes PUBLIC MBEDTLS_CONFIG_FILE="vservo_mbedtls_config.h")
  # For size: the key schedule runs once at start, and a block is 14 table rounds either way
  # (docs/target.md gives the flash and the instructions a step).
  target_compile_options(vservo_mbedtls_aes PRIVATE -Os)
  set(vservo_aes_library vservo_mbedtls_aes)
else()
  find_path(VSERVO_MBEDTLS_INCLUDE_DIR mbedtls/aes.h REQUIRED)
  find_library(VSERVO_MBEDCRYPTO_LIBRARY mbedcrypto REQUIRED)
  add_library(vservo_mbedcrypto INTERFACE)
  target_include_directories(vservo_mbedcrypto SYSTEM INTERFACE ${VSERVO_MBEDTLS_INCLUDE_DIR})
  target_link_libraries(vservo_mbedcrypto INTERFACE ${VSERVO_MBEDCRYPTO_LIBRARY})
  set(vservo_aes_library vservo_mbedcrypto)
endif()
add_library(vservo_crypto STATIC src/aes128_cmac.cpp src/sample_authentication.cpp)
add_library(vservo::crypto ALIAS vservo_crypto)
target_link_libraries(vservo_crypto PUBLIC vservo::common ${vservo_aes_library})
vservo_firmware_warnings(vservo_crypto)
