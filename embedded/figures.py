#!/usr/bin/python3
"""embedded/figures.py - footprint figures of granflow on one target variant
(make embedded-figures; see embedded/cross.mk for the files it reads).

Code size.  The library TU (fig_lib.c -> gf_lib.o, one section per function)
is linked with --gc-sections into fw.elf, whose main (fig_main.c) calls only
the nine firmware functions.  The link map names the object or archive
member of every input section kept, so the library's own .text and .rodata
are the sums of the sections kept from gf_lib.o - exact, and unaffected by
what else the firmware holds.  What the library pulls in from libm, libgcc
(soft-float helpers) and libc is reported from the same map, and the total
cost to a firmware is `size fw.elf` - `size base.elf` (the same main without
the calls).

Stack.  gcc's -fstack-usage (.su) gives each library function's frame, and
-fcallgraph-info=su (.ci) its calls, libcalls such as __aeabi_dmul
included.  Functions outside the library (libm, libgcc), which were not
compiled here, get a bound from the disassembly of fw.elf: every instruction
that lowers SP (push, stmdb sp!, vpush, sub sp) is summed, and bl / b.w to
another function are its calls.  Indirect calls (the root finders'
callbacks) go to the functions whose address the caller chain takes (R_ARM_ABS32
relocations to a function in gf_lib.o), taken from the nearest caller that
takes any; the context-insensitive bound (every address-taken function at
every indirect call) is printed too.  Worst case = the deepest chain from
gf_flow_solve, with its frames; any cycle is reported as recursion.

Heap.  `nm -u gf_lib.o` must name no allocator (malloc, free, calloc,
realloc and their reentrant forms, sbrk); gf_lib.o must have no .data/.bss.
Exits nonzero if it does.

Instructions.  fig_count.elf is run under qemu -icount shift=0.
"""
import argparse
import os
import re
import subprocess
import sys

FW_FUNCS = ["gf_bessel_j0", "gf_bessel_j1", "gf_bessel_y0", "gf_bessel_y1", "gf_bessel_i0",
            "gf_bessel_i1", "gf_h_stop", "gf_flow_solve", "gf_flow_at"]
HEAP_SYMS = {"malloc", "free", "calloc", "realloc", "_malloc_r", "_free_r", "_calloc_r",
             "_realloc_r", "sbrk", "_sbrk", "_sbrk_r", "memalign", "aligned_alloc",
             "posix_memalign", "alloca"}


def run(cmd):
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE,
                          universal_newlines=True).stdout


# ---------------------------------------------------------------- link map

ALLOC_OUT = {".text": "text", ".rodata": "rodata", ".data": "data", ".bss": "bss",
             ".ARM.exidx": "rodata", ".ARM.extab": "rodata", ".preinit_array": "rodata",
             ".init_array": "rodata", ".fini_array": "rodata"}


def origin_of(path):
    """'.../libm.a(lib_a-s_sin.o)' -> ('libm.a', 'lib_a-s_sin.o'); 'x/y.o' -> ('y.o', '')."""
    m = re.match(r"^(.*?)\(([^()]*)\)$", path)
    if m:
        return os.path.basename(m.group(1)), m.group(2)
    return os.path.basename(path), ""


def parse_map(path):
    """Input sections kept in allocated output sections: (out, name, size, origin, member)."""
    lines = open(path).read().split("\n")
    try:
        start = lines.index("Linker script and memory map")
    except ValueError:
        sys.exit("figures.py: %s: not a GNU ld map" % path)
    out = None
    res = []
    pending = None
    for line in lines[start + 1:]:
        m = re.match(r"^(\.\S+|/DISCARD/)(\s+0x[0-9a-f]+\s+0x[0-9a-f]+)?", line)
        if m and not line.startswith(" "):
            out = m.group(1)
            pending = None
            continue
        if pending is not None:
            m = re.match(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", line)
            if m:
                res.append((out, pending, int(m.group(2), 16)) + origin_of(m.group(3).strip()))
            pending = None
            continue
        m = re.match(r"^ (\.\S+|COMMON)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$", line)
        if m:
            res.append((out, m.group(1), int(m.group(3), 16)) + origin_of(m.group(4).strip()))
            continue
        m = re.match(r"^ (\.\S+|COMMON)\s*$", line)
        if m:
            pending = m.group(1)
    return [r for r in res if r[0] in ALLOC_OUT and r[2] > 0]


def kind_sums(sections, pred):
    s = {"text": 0, "rodata": 0, "data": 0, "bss": 0}
    for out, _name, size, org, mem in sections:
        if pred(org, mem):
            s[ALLOC_OUT[out]] += size
    return s


def size_berkeley(size_tool, elf):
    out = run([size_tool, elf]).split("\n")[1].split()
    return int(out[0]), int(out[1]), int(out[2])


def size_sysv(size_tool, obj):
    """Per-section sizes of an object (size -A)."""
    res = {}
    for line in run([size_tool, "-A", obj]).split("\n")[2:]:
        f = line.split()
        if len(f) >= 2 and f[1].isdigit():
            res[f[0]] = int(f[1])
    return res


# ---------------------------------------------------------------- stack

def parse_su(path):
    res = {}
    for line in open(path):
        f = line.rstrip("\n").split("\t")
        if len(f) == 3:
            name = f[0].rsplit(":", 1)[-1]
            res[name] = (int(f[1]), f[2])
    return res


def ci_name(title):
    # "gf_lib.c:gf__poly8" (static) or "gf_flow_solve" (global)
    return title.split(":", 1)[1] if ":" in title else title


def parse_ci(path):
    text = open(path).read()
    frames, calls = {}, {}
    for m in re.finditer(r'node: \{ title: "([^"]*)" label: "([^"]*)"', text):
        name = ci_name(m.group(1))
        b = re.search(r"\\n(\d+) bytes \(([^)]*)\)", m.group(2))
        if b:
            frames[name] = (int(b.group(1)), b.group(2))
    for m in re.finditer(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"', text):
        calls.setdefault(ci_name(m.group(1)), set()).add(ci_name(m.group(2)))
    return frames, calls


def address_taken(objdump, obj, funcs):
    """{function: set of functions of obj whose address it takes}."""
    res = {}
    sec = None
    for line in run([objdump, "-r", obj]).split("\n"):
        m = re.match(r"^RELOCATION RECORDS FOR \[\.text\.(.*)\]:", line)
        if m:
            sec = m.group(1)
            continue
        if line.startswith("RELOCATION RECORDS"):
            sec = None
            continue
        f = line.split()
        if sec and len(f) == 3 and f[1] == "R_ARM_ABS32":
            sym = f[2].split("+")[0]
            if sym.startswith(".text."):
                sym = sym[len(".text."):]
            if sym in funcs:
                res.setdefault(sec, set()).add(sym)
    return res


BRANCH_SKIP = ("bic", "bfi", "bfc", "bkpt", "bx", "blx")


def disasm_frames(nm, objdump, elf):
    """Bounds from the disassembly of a linked ELF.

    Returns ({function: (SP-lowering bytes, callees, dynamic?)}, {alias: function}).
    A function spans from its symbol to the next one; a direct branch into
    another function (call, tail call, or a jump into code shared with it, as
    in libgcc's soft-float routines) is an edge, and so is falling through the
    end into the next symbol (libgcc's __aeabi_dsub into __aeabi_dadd)."""
    addrs = {}
    for line in run([nm, "-n", elf]).split("\n"):
        f = line.split()
        if len(f) == 3 and f[1] in "TtWw" and not f[2].startswith("$"):
            addrs.setdefault(int(f[0], 16) & ~1, []).append(f[2])
    starts = sorted(addrs)
    canon = {a: addrs[a][0] for a in starts}
    alias = {n: canon[a] for a in starts for n in addrs[a]}

    def owner(addr):
        lo, hi = 0, len(starts) - 1
        if not starts or addr < starts[0]:
            return None
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if starts[mid] <= addr:
                lo = mid
            else:
                hi = mid - 1
        return canon[starts[lo]]

    res = {canon[a]: [0, set(), False] for a in starts}
    last = {}
    for line in run([objdump, "-d", "--no-show-raw-insn", elf]).split("\n"):
        m = re.match(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if not m:
            continue
        addr, op = int(m.group(1), 16), m.group(2)
        args = m.group(3).split(";")[0].split("@")[0].strip()
        cur = owner(addr)
        if cur is None:
            continue
        r = res[cur]
        if not (op.startswith(".") or op.startswith("nop")):  # literal pools, padding
            last[cur] = (op, args)
        base = op.split(".")[0]
        if base == "push" or (base == "stmdb" and args.startswith("sp!")):
            r[0] += 4 * reg_count(args)
        elif base == "vpush":
            r[0] += (8 if args.lstrip("{").startswith("d") else 4) * reg_count(args)
        elif base in ("sub", "subw") and re.match(r"^sp,\s*(sp,\s*)?#", args):
            r[0] += int(re.search(r"#(\d+|0x[0-9a-f]+)", args).group(1), 0)
        elif base in ("sub", "subw", "mov") and re.match(r"^sp,", args):
            r[2] = True  # SP set from a register: a dynamic frame
        elif base == "blx" and "<" not in args:
            r[2] = True  # an indirect call
        elif (op.startswith("b") and not op.startswith(BRANCH_SKIP)) or base in ("cbz", "cbnz"):
            t = re.search(r"(?:^|,\s*)([0-9a-f]+) <", args)
            if t:
                tgt = owner(int(t.group(1), 16))
                if tgt and tgt != cur:
                    r[1].add(tgt)
    for i, a in enumerate(starts[:-1]):
        f = canon[a]
        op, args = last.get(f, ("", ""))
        ends = (op in ("b", "b.n", "b.w", "udf", "udf.w") or op.startswith("bx") or
                (op.split(".")[0] in ("pop", "ldmia", "ldr") and "pc" in args))
        if f in last and not ends:
            r_next = canon[starts[i + 1]]
            res[f][1].add(r_next)
    return {k: (v[0], v[1], v[2]) for k, v in res.items()}, alias


def reg_count(args):
    regs = args[args.index("{") + 1:args.index("}")]
    n = 0
    for part in regs.split(","):
        part = part.strip()
        m = re.match(r"^([a-z]+)(\d+)-[a-z]+(\d+)$", part)
        n += int(m.group(3)) - int(m.group(2)) + 1 if m else 1
    return n


class Stack:
    def __init__(self, su, ci_frames, ci_calls, taken, dis, alias):
        self.su, self.cf, self.cc, self.taken, self.dis = su, ci_frames, ci_calls, taken, dis
        self.alias = alias
        self.all_taken = set().union(*taken.values()) if taken else set()
        self.cycles = []
        self.notes = set()

    def frame(self, f):
        if f in self.su:
            b, q = self.su[f]
            if q != "static":
                self.notes.add("%s: %s stack (%s)" % (f, q, b))
            return b, "su"
        if f in self.cf:
            return self.cf[f][0], "ci"
        f = self.alias.get(f, f)
        if f in self.dis:
            b, _c, dyn = self.dis[f]
            if dyn:
                self.notes.add("%s: SP lowered by a register or indirect call "
                               "(disassembly bound may be low)" % f)
            return b, "disasm"
        self.notes.add("%s: not found (counted as 0)" % f)
        return 0, "?"

    def callees(self, f, cbs):
        if f in self.cf or f in self.cc:  # a library function: the call graph
            out = set()
            for c in self.cc.get(f, ()):
                if c == "__indirect_call":
                    out |= cbs
                else:
                    out.add(c)
            return out
        return set(self.dis.get(self.alias.get(f, f), (0, set(), False))[1])

    def worst(self, f, cbs, context_sensitive, path=()):
        """(bytes, chain) of the deepest chain from f."""
        if f not in self.su and f not in self.cf:
            f = self.alias.get(f, f)
        if f in path:
            self.cycles.append(path[path.index(f):] + (f,))
            return 0, []
        if context_sensitive and self.taken.get(f):
            cbs = frozenset(self.taken[f])
        own, src = self.frame(f)
        best, chain = 0, []
        for c in sorted(self.callees(f, cbs)):
            d, ch = self.worst(c, cbs, context_sensitive, path + (f,))
            if d > best:
                best, chain = d, ch
        return own + best, [(f, own, src)] + chain


# ---------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser()
    for a in ("variant", "cpu", "dir", "count-elf", "board", "qemu", "timeout", "nm", "size",
              "objdump"):
        ap.add_argument("--" + a, required=True)
    a = ap.parse_args()
    d = a.dir
    obj, fw, base = os.path.join(d, "gf_lib.o"), os.path.join(d, "fw.elf"), os.path.join(d, "base.elf")
    ok = True
    out = []
    p = out.append

    p("== %s  (%s)" % (a.variant, a.cpu))

    # ---- sizes
    secs = parse_map(fw + ".map")
    lib = kind_sums(secs, lambda o, m: o == "gf_lib.o")
    p("code size, firmware calling %s:" % " ".join(FW_FUNCS))
    p("  granflow .text    %7d bytes   (its sections kept by --gc-sections, from the link map)"
      % lib["text"])
    p("  granflow .rodata  %7d bytes   (coefficient tables, constants)" % lib["rodata"])
    p("  granflow .data + .bss %3d bytes" % (lib["data"] + lib["bss"]))
    whole = size_sysv(a.size, obj)
    wt = sum(v for k, v in whole.items() if k.startswith(".text"))
    wr = sum(v for k, v in whole.items() if k.startswith(".rodata"))
    p("  whole library object, every function (size -A gf_lib.o): .text %d, .rodata %d" % (wt, wr))
    for arch, what in (("libm.a", "libm"), ("libgcc.a", "libgcc (soft-float helpers)"),
                       ("libc.a", "libc (errno, memcpy, ...)")):
        s = kind_sums(secs, lambda o, m, arch=arch: o == arch)
        members = sorted({m.replace("lib_a-", "") for _o, _n, _s, o, m in secs if o == arch})
        if s["text"] + s["rodata"] + s["data"] + s["bss"]:
            p("  + %-28s .text %6d, .rodata %5d, .data %4d, .bss %4d  (%d members)"
              % (what, s["text"], s["rodata"], s["data"], s["bss"], len(members)))
    ft, fd, _fb = size_berkeley(a.size, fw)
    bt, bd, _bb = size_berkeley(a.size, base)
    ram = kind_sums(secs, lambda o, m: True)
    ram_base = kind_sums(parse_map(base + ".map"), lambda o, m: True)
    p("  firmware cost, fw.elf - base.elf (size; all libraries included): flash %d bytes"
      " (text %d + data image %d), static RAM %d bytes (.data + .bss)"
      % (ft + fd - bt - bd, ft - bt, fd - bd,
         ram["data"] + ram["bss"] - ram_base["data"] - ram_base["bss"]))
    libc_data = kind_sums(secs, lambda o, m: o == "libc.a")["data"]
    if libc_data:
        p("    (the RAM is libc's struct _reent, %d bytes, for the errno that libm's"
          " wrappers set)" % libc_data)

    # ---- heap
    und = sorted(set(run([a.nm, "-u", obj]).split()) - {"U"})
    bad = sorted(set(und) & HEAP_SYMS)
    wr_secs = {k: v for k, v in whole.items()
               if (k.startswith(".data") or k.startswith(".bss")) and v > 0}
    p("heap: nm -u gf_lib.o: %s" % " ".join(und))
    if "fma" in und:
        p("  WARNING: the double build calls fma() (GF__HAVE_FMA from __ARM_FEATURE_FMA), but"
          " this FPU has no double FMA and newlib's fma() is x*y+z, not fused: the"
          " error-free products built on it lose their error term")
    if bad:
        ok = False
        p("  FAIL: allocator symbols referenced: %s" % " ".join(bad))
    else:
        p("  no malloc/free/calloc/realloc (nor sbrk, alloca): OK")
    if wr_secs:
        ok = False
        p("  FAIL: writable data in gf_lib.o: %s" % wr_secs)
    else:
        p("  no .data/.bss in gf_lib.o (no writable global state): OK")

    # ---- stack
    su = parse_su(os.path.join(d, "gf_lib.su"))
    cf, cc = parse_ci(os.path.join(d, "gf_lib.ci"))
    taken = address_taken(a.objdump, obj, set(su) | set(cf))
    dis, alias = disasm_frames(a.nm, a.objdump, fw)
    mism = [f for f in su if f in dis and dis[f][0] != su[f][0]]
    st = Stack(su, cf, cc, taken, dis, alias)
    total, chain = st.worst("gf_flow_solve", frozenset(), True)
    st2 = Stack(su, cf, cc, taken, dis, alias)
    total2, _chain2 = st2.worst("gf_flow_solve", frozenset(st2.all_taken), False)
    p("stack, worst case of gf_flow_solve (its own frame and every callee's): %d bytes" % total)
    p("  deepest chain (frame bytes; su = -fstack-usage, disasm = bound from fw.elf):")
    for f, b, src in chain:
        p("    %-28s %5d  %s" % (f, b, src))
    p("  callbacks (address-taken): %s" % "; ".join(
        "%s -> %s" % (k, ", ".join(sorted(v))) for k, v in sorted(taken.items())))
    p("  context-insensitive bound (any callback at any indirect call): %d bytes" % total2)
    # recursion is judged on the context-sensitive graph (each indirect call
    # goes to the callbacks its caller chain passes); the context-insensitive
    # one lets every callback run at every indirect call, so its cycles
    # (e.g. the friction solver's callback inside the flow solver's own phase
    # inversion) are not paths the code can take
    if st.cycles:
        ok = False
        p("  RECURSION: %s" % "; ".join(" -> ".join(c) for c in st.cycles[:5]))
    else:
        p("  recursion: none (the call graph from gf_flow_solve, each indirect call to"
          " the callbacks its caller chain passes, is acyclic)")
    if st2.cycles:
        p("  (the context-insensitive graph has %d cycle(s) through callbacks no caller"
          " passes there, e.g. %s: not paths the code can take)"
          % (len(st2.cycles), " -> ".join(st2.cycles[0])))
    for n in sorted(st.notes):
        p("  note: %s" % n)
    if mism:
        p("  note: disassembly bound differs from .su for: %s" % ", ".join(
            "%s (%d vs %d)" % (f, dis[f][0], su[f][0]) for f in mism[:6]))
    else:
        p("  check: the disassembly bound equals .su for all %d library functions in fw.elf"
          % len([f for f in su if f in dis]))
    p("  add 32 bytes per exception nesting level (+72 with a lazily stacked FP context on M4F)")

    # ---- instructions
    cmd = ["timeout", a.timeout, a.qemu, "-M", a.board, "-icount", "shift=0,align=off,sleep=off",
           "-nographic", "-semihosting-config", "enable=on,target=native",
           "-kernel", a.count_elf]
    r = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    p("instructions on the target (qemu -icount shift=0, dual timer; instructions, not cycles):")
    for line in r.stdout.split("\n"):
        if line.startswith(("gf_", "calibration", "FAIL")):
            p("  " + line)
    if r.returncode != 0:
        ok = False
        p("  FAIL: fig_count exited %d" % r.returncode)

    print("\n".join(out))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
