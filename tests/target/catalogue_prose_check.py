#!/usr/bin/env python3
"""An image's flash holds the catalogue's names but none of its prose (catalogue_prose.hpp).

Usage: catalogue_prose_check.py --elf IMAGE --objcopy OBJCOPY
The loadable bytes of the image (objcopy -O binary) must contain the message names the
controller's diagnostics use, and none of the signal and message comments that only the host's
DBC export reads. The names are the check's control: a search that found nothing would find no
comments either.
"""
import argparse
import subprocess
import sys
import tempfile

NAMES = [b"MomentSample", b"CameraVelocity", b"SetTargetMAC"]
PROSE = [
    b"alive counter, +1 (mod 16) per sample",       # every message's counter signal
    b"image moments of the tracked object",         # the MomentSample message
    b"camera velocity commanded to the arm",        # the CameraVelocity message
    b"AES-128-CMAC over id, session, freshness",    # every authenticated message's MAC signal
    b"0 desired L*, 1 current L, 2 their mean",     # a SelectMode signal
]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--elf", required=True)
    parser.add_argument("--objcopy", required=True)
    args = parser.parse_args()
    with tempfile.NamedTemporaryFile(suffix=".bin") as flash:
        subprocess.run([args.objcopy, "-O", "binary", args.elf, flash.name], check=True)
        image = open(flash.name, "rb").read()
    missing = [n.decode() for n in NAMES if n not in image]
    present = [p.decode() for p in PROSE if p in image]
    if missing:
        print(f"catalogue_prose_check: FAILED: names missing from the image: {missing}")
        return 1
    if present:
        print(f"catalogue_prose_check: FAILED: catalogue prose in the image: {present}")
        return 1
    print(f"catalogue_prose_check: {len(NAMES)} names present, none of {len(PROSE)} comments ({len(image)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
