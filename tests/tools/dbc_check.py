#!/usr/bin/env python3
"""The checked-in DBC is what vs-dbc prints, and it really describes the frames vservo sends.

An independent reader of the DBC (nothing shared with the C++ code) decodes vs-dbc's example
candump log — Intel byte order, sign, factor and offset, multiplexing — and every decoded value
must equal the value the C++ encoder was given, within half a quantisation step. The E2E CRC of
every frame is recomputed here from the description in docs/protocol.md.

usage: dbc_check.py BIN_DIR DBC_FILE
"""
import re
import subprocess
import sys


def parse_dbc(text):
    messages = {}
    cycle = {}
    current = None
    for line in text.splitlines():
        m = re.match(r"BO_ (\d+) (\w+): (\d+) (\w+)", line)
        if m:
            current = {"name": m.group(2), "length": int(m.group(3)), "signals": {}}
            messages[int(m.group(1))] = current
            continue
        s = re.match(r" SG_ (\w+)(?: (M|m\d+))? : (\d+)\|(\d+)@([01])([+-]) \(([^,]+),([^)]+)\) \[([^|]+)\|([^]]+)\] \"([^\"]*)\" (\w+)", line)
        if s:
            assert current is not None, line
            mux = s.group(2)
            current["signals"][s.group(1)] = {
                "mux": mux, "start": int(s.group(3)), "length": int(s.group(4)), "intel": s.group(5) == "1",
                "signed": s.group(6) == "-", "factor": float(s.group(7)), "offset": float(s.group(8)),
                "min": float(s.group(9)), "max": float(s.group(10)),
            }
            continue
        c = re.match(r'BA_ "GenMsgCycleTime" BO_ (\d+) (\d+);', line)
        if c:
            cycle[int(c.group(1))] = int(c.group(2))
    return messages, cycle


def raw_field(data, start, length):
    value = int.from_bytes(bytes(data) + bytes(8 - len(data)), "little")
    return (value >> start) & ((1 << length) - 1)


def physical(signal, data):
    raw = raw_field(data, signal["start"], signal["length"])
    if signal["signed"] and raw & (1 << (signal["length"] - 1)):
        raw -= 1 << signal["length"]
    return raw * signal["factor"] + signal["offset"]


def crc8_sae_j1850(data):
    state = 0xFF
    for byte in data:
        state ^= byte
        for _ in range(8):
            state = ((state << 1) ^ 0x1D) & 0xFF if state & 0x80 else (state << 1) & 0xFF
    return state ^ 0xFF


def main():
    bin_dir, dbc_path = sys.argv[1], sys.argv[2]
    printed = subprocess.run([bin_dir + "/vs-dbc"], check=True, capture_output=True, text=True).stdout
    with open(dbc_path) as f:
        checked_in = f.read()
    if printed != checked_in:
        sys.exit(f"{dbc_path} differs from what vs-dbc prints: regenerate it with build/bin/vs-dbc > {dbc_path}")
    with open(dbc_path.replace("vservo.dbc", "protocol.md")) as f:
        protocol_md = f.read()
    for option in ("--markdown", "--bus-load"):
        block = subprocess.run([bin_dir + "/vs-dbc", option], check=True, capture_output=True, text=True).stdout
        marked = f"<!-- BEGIN vs-dbc {option} -->\n{block}<!-- END vs-dbc {option} -->"
        if marked not in protocol_md:
            sys.exit(f"docs/protocol.md: the block of 'vs-dbc {option}' is stale: paste its output between the markers")
    messages, cycle = parse_dbc(checked_in)
    assert messages, "no messages parsed"
    for id_, m in messages.items():
        assert id_ <= 0x7FF and 2 <= m["length"] <= 8, m["name"]
        assert any(n.endswith("CRC") for n in m["signals"]) and any(n.endswith("Counter") for n in m["signals"]), m["name"]
    for name, period in [("MomentSample", 10), ("ObjectPose", 10), ("CameraVelocity", 10), ("ControllerHeartbeat", 50)]:
        ids = [i for i, m in messages.items() if m["name"] == name]
        assert ids and cycle.get(ids[0]) == period, f"{name} GenMsgCycleTime"

    log = subprocess.run([bin_dir + "/vs-dbc", "--example-log"], check=True, capture_output=True, text=True).stdout
    expected = None
    frames = 0
    for line in log.splitlines():
        if line.startswith("# ") and " frame " in line:
            expected = dict(kv.split("=") for kv in line.split(":", 1)[1].split())
            continue
        if line.startswith("#") or not line:
            continue
        frame_id, data_hex = line.split()[2].split("#")
        frame_id = int(frame_id, 16)
        data = bytes.fromhex(data_hex)
        m = messages[frame_id]
        assert len(data) == m["length"], line
        assert data[0] == crc8_sae_j1850(bytes([frame_id & 0xFF, frame_id >> 8]) + data[1:]), f"CRC of {line}"
        mux_value = None
        for name, s in m["signals"].items():
            if s["mux"] == "M":
                mux_value = int(physical(s, data))
        decoded = {}
        for name, s in m["signals"].items():
            if s["mux"] and s["mux"] != "M" and int(s["mux"][1:]) != mux_value:
                continue
            if name.endswith("CRC") or name.endswith("Counter") or s["mux"] == "M":
                continue
            decoded[name] = (physical(s, data), s["factor"])
        assert set(decoded) == set(expected), f"{m['name']}: DBC gives {sorted(decoded)}, encoder wrote {sorted(expected)}"
        for name, (value, factor) in decoded.items():
            want = float(expected[name])
            assert abs(value - want) <= 0.5 * factor * (1 + 1e-9) + 1e-12, f"{m['name']}.{name}: {value} != {want}"
        frames += 1
    assert frames >= len(messages), frames
    print(f"DBC up to date; {frames} frames of {len(messages)} messages decode to the encoded values")


if __name__ == "__main__":
    main()
