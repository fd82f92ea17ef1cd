"""A receiver's check of an authenticated sample, for the analysis of captures: what
common/include/vservo/protocol/sample_authentication.hpp does, computed independently.

The authenticator (a sample's last frame) carries the low 16 bits of the sample's freshness value
(bytes 2-3) and the first 4 bytes of AES-128-CMAC_K(id ‖ session ‖ freshness ‖ bytes 1-7 of every
data frame ‖ byte 1 of the authenticator) (bytes 4-7, Intel order, tag byte 0 the most significant).
The receiver expands the low bits to the smallest freshness value above the last it accepted in
the session, checks the MAC with it, and only then takes the sample (docs/protocol.md,
"Authentication"). The CMAC is Python's cryptography's (Debian's python3-cryptography), not the
controller's code."""
import re

from cryptography.hazmat.primitives import cmac
from cryptography.hazmat.primitives.ciphers import algorithms

FRESHNESS_STEP = 1 << 16


def read_key(path):
    """The 16 bytes of a key file: 32 hex digits, '#' starts a comment."""
    digits = "".join(re.sub(r"#.*", "", line) for line in open(path))
    digits = re.sub(r"[^0-9a-fA-F]", "", digits)
    if len(digits) != 32:
        raise ValueError(f"{path}: expected 32 hex digits, found {len(digits)}")
    return bytes.fromhex(digits)


def sample_mac(key, can_id, session, freshness, payloads):
    """The truncated MAC of a sample whose frames' data (8 bytes each, the authenticator last) are
    `payloads`, with the full freshness value."""
    c = cmac.CMAC(algorithms.AES(key))
    c.update(bytes([can_id & 0xFF, can_id >> 8]) + session.to_bytes(4, "little") + freshness.to_bytes(4, "little"))
    for data in payloads[:-1]:
        c.update(bytes(data[1:8]))
    c.update(bytes(payloads[-1][1:2]))
    return int.from_bytes(c.finalize()[:4], "big")


class FreshnessWindow:
    """The last freshness value a receiver accepted in the current session."""

    def __init__(self):
        self.last = None

    def expand(self, low_bits):
        """The full value the low bits stand for, or None past 2^32 (the sender must renew the session)."""
        if self.last is None:
            return low_bits
        candidate = (self.last & ~(FRESHNESS_STEP - 1)) | low_bits
        if candidate <= self.last:
            candidate += FRESHNESS_STEP
        return candidate if candidate < 1 << 32 else None

    def accept(self, freshness):
        self.last = freshness

    def reset(self):
        self.last = None


def verified_freshness(key, can_id, session, payloads, window):
    """The sample's full freshness value if its MAC checks out against the window, else None (the
    window unchanged either way: the caller accepts the value once it takes the sample)."""
    authenticator = payloads[-1]
    low = int.from_bytes(authenticator[2:4], "little")
    received = int.from_bytes(authenticator[4:8], "little")
    freshness = window.expand(low)
    if freshness is None or sample_mac(key, can_id, session, freshness, payloads) != received:
        return None
    return freshness
