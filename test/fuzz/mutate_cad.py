#!/usr/bin/env python3
# Copyright (c) 2026 The Advancing_front_surface_mesher authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mutation fuzzing of the CAD readers: files truncated, with bytes flipped, lines dropped,
duplicated or swapped, numbers replaced by NaN, 1e308, 0 or negative values, and entity
references pointing nowhere, each given to `afsm mesh` and `afsm info` under a time limit.

Every run must end with exit 0 and a complete mesh, 2 (unreadable, with a reason), 3 (faces
failed, named) or 5 (a named CAD defect): never a signal, a sanitizer report, a hang, exit 1
(kept for bad command lines), an error without a message, or an output file after a failure.

The mutants are a function of --seed and their number only: the same command makes the same
files, whatever --jobs. Misbehaving inputs are kept in --keep with the command that shows them.

  python3 test/fuzz/mutate_cad.py --afsm build/src/afsm --inputs ../shared/data/cad/*.step \\
      --count 200 --seed 1 --timeout 60 --jobs 2 --keep /tmp/fuzz-failures
"""

import argparse
import concurrent.futures
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

NUMBER = re.compile(rb"(?<![A-Za-z_#$])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[EeDd][-+]?\d+)?")
STEP_REF = re.compile(rb"#\d+")
REPLACEMENTS = [b"NaN", b"nan", b"1e308", b"-1e308", b"1.E+308", b"0", b"0.", b"-1", b"-0.5",
                b"1e-308", b"inf", b"99999999999999999999"]
MUTATIONS = ["truncate", "flip", "drop_lines", "duplicate_lines", "swap_lines", "number",
             "numbers", "reference"]


def mutate(data, rng):
    """One mutant of `data` and the name of what was done."""
    kind = rng.choice(MUTATIONS)
    if kind == "truncate" or len(data) < 16:
        return data[: rng.randrange(max(1, len(data)))], "truncate"
    if kind == "flip":
        b = bytearray(data)
        for _ in range(rng.randint(1, 16)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b), kind
    lines = data.split(b"\n")
    if kind in ("drop_lines", "duplicate_lines", "swap_lines"):
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(lines))
            if kind == "drop_lines" and len(lines) > 1:
                del lines[i]
            elif kind == "duplicate_lines":
                lines.insert(i, lines[i])
            else:
                j = rng.randrange(len(lines))
                lines[i], lines[j] = lines[j], lines[i]
        return b"\n".join(lines), kind
    if kind in ("number", "numbers"):
        spans = [m.span() for m in NUMBER.finditer(data)]
        if not spans:
            return data[: len(data) // 2], "truncate"
        chosen = sorted(rng.sample(spans, min(len(spans), 1 if kind == "number" else 32)))
        out, last = bytearray(), 0
        for a, b in chosen:
            out += data[last:a] + rng.choice(REPLACEMENTS)
            last = b
        return bytes(out + data[last:]), kind
    # A reference to an entity that does not exist: a STEP '#n', else an integer (IGES
    # directory pointers, BREP shape and geometry indices).
    refs = [m.span() for m in STEP_REF.finditer(data)]
    prefix = b"#"
    if not refs:
        refs = [m.span() for m in re.finditer(rb"(?<![\d.Ee+-])\d{1,6}(?![\d.Ee])", data)]
        prefix = b""
    if not refs:
        return data[: len(data) // 2], "truncate"
    out, last = bytearray(), 0
    for a, b in sorted(rng.sample(refs, min(len(refs), rng.randint(1, 4)))):
        out += data[last:a] + prefix + str(rng.choice([0, 999999, 2**31 + 7, 3])).encode()
        last = b
    return bytes(out + data[last:]), "reference"


def complete_mesh(path):
    """Whether an OFF file holds the vertex and face counts its header gives."""
    try:
        with open(path, "rb") as f:
            lines = [l for l in f.read().split(b"\n") if l.strip() and not l.startswith(b"#")]
        if not lines or lines[0].strip() != b"OFF":
            return False
        nv, nf = (int(x) for x in lines[1].split()[:2])
        faces = lines[2 + nv: 2 + nv + nf]
        return nf > 0 and len(faces) == nf and all(int(l.split()[0]) == 3 for l in faces) and \
            len(lines) == 2 + nv + nf
    except (ValueError, IndexError, OSError):
        return False


SANITIZER = re.compile(r"ERROR: (Address|Leak|Memory|Thread)Sanitizer|runtime error:|"
                       r"SUMMARY: UndefinedBehaviorSanitizer")


def run(cmd, timeout):
    """(exit code or 'signal N' or 'hang', stderr text, seconds)."""
    start = time.monotonic()
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        return "hang", (err + out).decode(errors="replace"), time.monotonic() - start
    rc = p.returncode
    # `afsm info` reports validation issues (exit 3) on its standard output.
    text = (err + out if cmd[1] == "info" and rc == 3 else err).decode(errors="replace")
    return (rc if rc >= 0 else "signal %d" % -rc), text, time.monotonic() - start


def judge(command, rc, err, output=None):
    """What is wrong with one run, '' when nothing."""
    if SANITIZER.search(err):
        return "sanitizer report"
    if isinstance(rc, str):
        return rc
    if rc not in (0, 2, 3, 5):
        return "exit %d" % rc
    if rc != 0 and not err.strip():
        return "exit %d without a message" % rc
    if output is not None:
        if rc == 0 and not complete_mesh(output):
            return "exit 0 with an incomplete mesh"
        if rc != 0 and os.path.exists(output):
            return "output written after exit %d" % rc
        leftovers = [f for f in os.listdir(os.path.dirname(output))
                     if f != os.path.basename(output)]
        if leftovers:
            return "files left behind: " + " ".join(sorted(leftovers))
    return ""


def one(args, index, source, data):
    rng = random.Random(args.seed * 1000003 + index)
    mutant, kind = mutate(data, rng)
    ext = os.path.splitext(source)[1]
    work = tempfile.mkdtemp(prefix="afsm_fuzz_")
    try:
        path = os.path.join(work, "input%s" % ext)
        with open(path, "wb") as f:
            f.write(mutant)
        outdir = os.path.join(work, "out")
        os.mkdir(outdir)
        output = os.path.join(outdir, "mesh.off")
        results = []
        for command, cmd, out in (
                ("info", [args.afsm, "info", path, "--time-limit", str(args.mesh_time_limit)],
                 None),
                ("mesh", [args.afsm, "mesh", path, "-o", output, "-q", "--relative-size",
                          str(args.relative_size), "--time-limit", str(args.mesh_time_limit)], output)):
            rc, err, seconds = run(cmd, args.timeout)
            problem = judge(command, rc, err, out)
            results.append({"command": command, "exit": rc, "seconds": round(seconds, 2),
                            "problem": problem, "message": err.strip().splitlines()[-1:] })
        bad = [r for r in results if r["problem"]]
        if bad and args.keep:
            os.makedirs(args.keep, exist_ok=True)
            name = "%s_%d_%s%s" % (os.path.splitext(os.path.basename(source))[0], index, kind, ext)
            shutil.copy(path, os.path.join(args.keep, name))
        return {"index": index, "source": os.path.basename(source), "mutation": kind,
                "bytes": len(mutant), "runs": results}
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--afsm", required=True)
    ap.add_argument("--inputs", nargs="+", required=True, help="CAD files to mutate")
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--first", type=int, default=0,
                    help="index of the first mutant: runs of one seed split into pieces add up")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=60, help="seconds per command")
    ap.add_argument("--mesh-time-limit", type=float, default=30,
                    help="--time-limit given to afsm mesh")
    ap.add_argument("--relative-size", type=float, default=0.04,
                    help="--relative-size given to afsm mesh (coarse: many mutants a minute)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--budget", type=float, default=0,
                    help="stop starting new mutants after this many seconds (0: none)")
    ap.add_argument("--keep", help="folder for the inputs that misbehave")
    ap.add_argument("--out", help="JSON lines of every run")
    args = ap.parse_args()
    sources = sorted(set(args.inputs))
    data = {s: open(s, "rb").read() for s in sources}
    start = time.monotonic()
    results = []
    # Each run is written when it ends, so that a run cut short still says what it saw.
    log = open(args.out, "w") if args.out else None
    end = args.first + args.count
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        pending = set()
        index = args.first
        while index < end or pending:
            while index < end and len(pending) < 2 * args.jobs and \
                    not (args.budget and time.monotonic() - start > args.budget):
                s = sources[index % len(sources)]
                pending.add(pool.submit(one, args, index, s, data[s]))
                index += 1
            if not pending:
                break
            done, pending = concurrent.futures.wait(
                pending, return_when=concurrent.futures.FIRST_COMPLETED)
            for f in done:
                results.append(f.result())
                if log:
                    log.write(json.dumps(results[-1]) + "\n")
                    log.flush()
            if args.budget and time.monotonic() - start > args.budget:
                index = end
    if log:
        log.close()
    results.sort(key=lambda r: r["index"])
    tally, bad = {}, []
    for r in results:
        for x in r["runs"]:
            key = x["command"] + " " + (x["problem"] or "ok exit %s" % x["exit"])
            tally[key] = tally.get(key, 0) + 1
            if x["problem"]:
                bad.append((r, x))
    print("%d mutants of %d files, seed %d, %.0f s" %
          (len(results), len(sources), args.seed, time.monotonic() - start))
    for k in sorted(tally):
        print("  %6d  %s" % (tally[k], k))
    for r, x in bad[:50]:
        print("MISBEHAVED: mutant %d (%s of %s, %d bytes): afsm %s: %s %s" %
              (r["index"], r["mutation"], r["source"], r["bytes"], x["command"], x["problem"],
               " ".join(x["message"])))
    print("%d passed, %d failed" % (sum(len(r["runs"]) for r in results) - len(bad), len(bad)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
