#!/usr/bin/env python3
"""The pair-kernel objects in libsoildem_repose.a are safe to link into a generic binary and round as the scalar loop.

1. No escaped inline function: every weak (COMDAT) symbol an instruction-set file defines must be its own (the
   kernels, or a function of the pack types, soildem::simd). An inline function the generic code also uses
   (Eigen's, std's, a law's double instantiation) emitted there would carry AVX encodings, and the linker may keep
   that copy for the whole binary: an illegal instruction on a CPU without them.
2. No fused multiply-add: the files are compiled with -ffp-contract=off, so the kernels contain no vfmadd/vfmsub/
   vfnmadd (an FMA rounds once where the scalar loop rounds twice).
Usage: check_kernel_objects.py LIBRARY. Exit 0 when both hold (and both kernel objects are found), 1 otherwise.
"""
import os
import re
import subprocess
import sys
import tempfile

lib = sys.argv[1]
kernels = ("pair_kernel_avx2.cpp.o", "pair_kernel_avx512.cpp.o")


def members(text):
    """{member: [lines]} from nm/objdump output on an archive ('member:' or 'In archive ...' headers)."""
    out, cur = {}, None
    for line in text.splitlines():
        m = re.match(r"^(\S+\.o):(?:\s+file format.*)?$", line)
        if m:
            cur = os.path.basename(m.group(1))
            out.setdefault(cur, [])
        elif cur:
            out[cur].append(line)
    return out


with tempfile.TemporaryDirectory() as tmp:  # the two members alone (objdump of the whole library takes seconds)
    present = subprocess.run(["ar", "t", lib], check=True, capture_output=True, text=True).stdout.split()
    found = [k for k in kernels if k in present]
    if found:
        subprocess.run(["ar", "x", os.path.abspath(lib)] + found, check=True, cwd=tmp)
    objs = [os.path.join(tmp, k) for k in found]
    run = lambda *cmd: subprocess.run(list(cmd) + objs, check=True, capture_output=True, text=True).stdout if objs else ""
    nm = members(run("nm", "-C", "--defined-only"))
    dis = members(run("objdump", "-d", "--no-show-raw-insn"))
bad = []
for k in kernels:
    if k not in nm or k not in dis:
        bad.append(f"{k}: not in {lib}")
        continue
    for line in nm[k]:
        parts = line.split(None, 2)
        if len(parts) == 3 and parts[1] in ("W", "V", "u"):
            name = parts[2]
            if not (name.startswith("void soildem::pair_kernel<") or name.startswith("soildem::pair_kernel<")
                    or "soildem::simd::" in name):
                bad.append(f"{k}: weak symbol not the kernel's own: {name[:160]}")
    fma = [l for l in dis[k] if re.search(r"\bv(f|fn)m(add|sub)", l)]
    if fma:
        bad.append(f"{k}: {len(fma)} fused multiply-add instructions, e.g. {fma[0].strip()}")
    weak = sum(1 for l in nm[k] if len(l.split(None, 2)) == 3 and l.split(None, 2)[1] in ("W", "V"))
    if not fma:
        print(f"{k}: {weak} weak symbols, {sum(1 for l in dis[k] if re.search(r'ymm|zmm', l))} vector instructions, no FMA")
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
