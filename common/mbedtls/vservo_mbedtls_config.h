/* The Mbed TLS configuration of the cross builds, which compile Debian's mbedtls source (fetched
 * by scripts/setup.sh) instead of linking the host's libmbedcrypto: only the AES block cipher,
 * which the bus's AES-128-CMAC (common/include/vservo/protocol/aes128_cmac.hpp) runs on.
 *  - ROM tables: the S-boxes and round tables are constants in flash, not computed into RAM at the
 *    first use (no initialisation order to get wrong, nothing writable to corrupt);
 *  - fewer tables: one round table and rotations instead of four, about 6 KiB less flash for a
 *    few cycles a round (docs/target.md gives the size and the cost). */
#ifndef VSERVO_MBEDTLS_CONFIG_H
#define VSERVO_MBEDTLS_CONFIG_H

#define MBEDTLS_AES_C
#define MBEDTLS_AES_ROM_TABLES
#define MBEDTLS_AES_FEWER_TABLES

#include "mbedtls/check_config.h"

#endif
