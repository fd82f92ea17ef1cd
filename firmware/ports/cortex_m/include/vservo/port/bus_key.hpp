// The installation's bus key, read from its own flash section (.bus_key, mps2.ld). This build
// fills the section from a key file at configure time (VSERVO_IMAGE_KEY_FILE, by default the
// tests' key: the QEMU image is a test image); an installation programs its own key there.
#pragma once

#include "vservo/protocol/aes128_cmac.hpp"

namespace vservo::port {

protocol::AesKey installed_bus_key();

}  // namespace vservo::port
