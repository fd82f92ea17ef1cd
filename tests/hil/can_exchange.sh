#!/bin/sh
# A raw CAN exchange on vcan0 with can-utils, for the runner's own test (runner_test.py):
# candump logs into OUT/candump.log what cansend sends. Run through with_vcan.sh.
# usage: can_exchange.sh OUT
set -eu
out=$1
log="$out/candump.log"
# Marker and test frames: a standard, an extended (29-bit), an empty and a remote frame.
marker=7FF#
frames="123#DEADBEEF 1F334455#0011223344556677 000# 321#R"
rm -f "$log"
candump -L vcan0 >"$log" &
dump=$!
# candump binds its socket some time after it starts: send the marker until it shows up.
tries=0
until grep -q "vcan0 $marker" "$log" 2>/dev/null; do
  tries=$((tries + 1))
  [ $tries -le 100 ] || { echo "can_exchange: candump saw no marker frame in 10 s" >&2; kill $dump; exit 1; }
  cansend vcan0 "$marker"
  sleep 0.1
done
for f in $frames; do cansend vcan0 "$f"; done
last=${frames##* }
tries=0
until grep -q "vcan0 $last\$" "$log"; do
  tries=$((tries + 1))
  [ $tries -le 100 ] || { echo "can_exchange: $last did not reach candump in 10 s" >&2; kill $dump; exit 1; }
  sleep 0.1
done
kill $dump
