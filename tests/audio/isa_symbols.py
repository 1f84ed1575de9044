#!/usr/bin/env python3
"""The per-instruction-set objects of the audio library (audio/src/kernels.hpp) define nothing that
another object could define too: every global symbol (strong or weak) of each is in its own namespace
versor::audio::detail::isa_<name>. A shared inline function (a template, a header's helper) emitted
out of line from an AVX-512 object would be a weak symbol the linker may keep for every caller, and a
CPU without AVX-512 would then die of an illegal instruction in the baseline path.

Usage: isa_symbols.py NAME=OBJ[:OBJ...] ...   (e.g. avx512=a.o:b.o); nm from binutils.
"""
import subprocess
import sys

bad, checked = [], 0
for arg in sys.argv[1:]:
    name, _, objects = arg.partition("=")
    prefix = f"versor::audio::detail::isa_{name}::"
    for obj in filter(None, objects.split(":")):
        out = subprocess.run(["nm", "-C", "--defined-only", obj], check=True, capture_output=True, text=True).stdout
        for line in out.splitlines():
            parts = line.split(None, 2)
            if len(parts) < 3:
                continue
            kind, symbol = parts[1], parts[2]
            # global kinds: upper case (T, D, B, R, W, V, …), u (unique global) and i (indirect function)
            if not (kind.isupper() or kind in "ui"):
                continue
            checked += 1
            if not symbol.startswith(prefix):
                bad.append(f"{obj}: {kind} {symbol}")
if checked == 0:
    sys.exit("isa_symbols: no global symbol found: wrong objects given?")
if bad:
    print("global symbols outside their instruction set's namespace:", *bad, sep="\n  ")
    sys.exit(1)
print(f"isa_symbols: {checked} global symbols, each in its instruction set's namespace")
