#!/usr/bin/python3
"""Flash and RAM of a Cortex-M image against budgets, from its section headers (arm-none-eabi-size
-A). Flash holds everything loaded: vectors, code, read-only data, unwind and init tables, and the
initial values of .data. RAM holds .data, .bss and the stack reservation. Also prints the classic
text/data/bss line (arm-none-eabi-size -B). Standard library only.

Usage: size_budget.py --elf IMAGE.elf --flash BYTES --ram BYTES [--size arm-none-eabi-size]
Exit status 0 within both budgets, 1 above one, 2 for bad input (named).
"""
import argparse
import subprocess
import sys

FLASH_SECTIONS = (".vectors", ".text", ".ARM.exidx", ".init_array", ".installation", ".data")
RAM_SECTIONS = (".data", ".bss", ".stack")


def sections(elf, size_tool):
    out = subprocess.run([size_tool, "-A", elf], check=True, capture_output=True, text=True).stdout
    table = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0].startswith(".") and parts[1].isdigit():
            table[parts[0]] = int(parts[1])
    return table


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--elf", required=True)
    parser.add_argument("--size", default="arm-none-eabi-size")
    parser.add_argument("--flash", type=int, required=True, help="flash budget, bytes")
    parser.add_argument("--ram", type=int, required=True, help="RAM budget, bytes (stack included)")
    args = parser.parse_args()
    try:
        table = sections(args.elf, args.size)
        berkeley = subprocess.run([args.size, "-B", args.elf], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"size_budget: {args.elf}: cannot read sections with {args.size}: {e}", file=sys.stderr)
        return 2
    unknown = sorted(s for s in table if s not in FLASH_SECTIONS + RAM_SECTIONS and s.startswith((".text", ".data",
                                                                                                 ".bss", ".rodata")))
    if unknown:
        print(f"size_budget: {args.elf}: sections outside the linker script's layout: {', '.join(unknown)}",
              file=sys.stderr)
        return 2
    flash = sum(table.get(s, 0) for s in FLASH_SECTIONS)
    ram = sum(table.get(s, 0) for s in RAM_SECTIONS)
    print(berkeley.rstrip())
    print(f"flash {flash} bytes ({flash / 1024:.1f} KiB) of {args.flash} budget; "
          f"RAM {ram} bytes ({ram / 1024:.1f} KiB, stack {table.get('.stack', 0)}) of {args.ram} budget")
    failed = False
    for what, used, budget in (("flash", flash, args.flash), ("RAM", ram, args.ram)):
        if used > budget:
            print(f"size_budget: FAILED: {what} {used} bytes exceed the budget of {budget}", file=sys.stderr)
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
