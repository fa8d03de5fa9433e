#!/usr/bin/python3
"""Mutation campaign: runs Frost on N seeded mutations of a parameter file, a packing file or a
checkpoint, and prints a table of what happened.

  contrib/faults/mutate.py FROST --kind prm|packing|checkpoint [-n 1000] [--seed 1] [--jobs 2]
                           [--timeout 60] [--work DIR] [--keep DIR] [--ranks N]

With --ranks N every run is 'mpirun -np N FROST' (use --jobs 1 on 2 cores). mpirun's own notices
(a rank's non-zero exit) are not counted as messages; one that reports a signal is a crash. A
run that times out on N ranks is run again on one: if it ends there, it is a hang (ranks waiting
for each other), otherwise a long run.

Every run must end in one of three ways:
  ran      exit 0;
  refused  exit 1, one line 'frost: error: ...' on stderr, and no output directory;
  stopped  a run that started and stopped itself with one line 'frost: stopped: ...' (a state
           that is not finite, an RVE that failed: exit 3 or 4).
A run still stepping at the timeout is a 'long run' (a mutation that asks for a late end time, a
small step or many cells), listed but not a failure. Anything else is a failure: a crash (a
signal, an internal error), a hang (no first step within the timeout), a refusal that wrote
output, or more than one message. Failing inputs are copied to
--keep (default: WORK/failures) with their stderr, so that they can become tests.

The mutations are byte- and line-level. Binary files (packing state files, checkpoints) are
mutated with their checksum and length fields repaired in most cases, so that the mutation
reaches the reader's checks of the contents and not only the checksum.
"""

import argparse
import os
import random
import re
import shutil
import struct
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

here = os.path.dirname(os.path.abspath(__file__))
base_scene = os.path.join(here, "fuzz_scene.prm")

FNV_OFFSET = 1469598103934665603  # Frost's basis (dem::fnv1a)
FNV_PRIME = 1099511628211
MASK = (1 << 64) - 1


def fnv1a(data, h=FNV_OFFSET):
    for b in data:
        h ^= b
        h = (h * FNV_PRIME) & MASK
    return h


special_tokens = ["0", "-1", "1e300", "-1e300", "1e-300", "nan", "inf", "-inf", "", "abc",
                  "1/0", "sqrt(-1)", "log(0)", "(", "1,", ",", ";", "x" * 2000, "1e999",
                  "2147483648", "-2147483649", "4294967296", "0.5", "true", "none", "="]

special_doubles = [float("nan"), float("inf"), float("-inf"), 0.0, -0.0, -1.0, 1e308, -1e308,
                   1e-308, 5e-324, 1e20, -1e20, 1e-20]
special_u64 = [0, 1, 2, 3, 2**31, 2**32, 2**63, MASK, 100000, 2**40]


def mutate_text(text, rng, entries):
    """One random mutation of a parameter file's text."""
    lines = text.split("\n")
    op = rng.randrange(9)
    settable = [i for i, l in enumerate(lines) if re.match(r"\s*set\s", l)]
    if op == 0 and settable:  # a value replaced by a special token
        i = rng.choice(settable)
        key = lines[i].split("=")[0]
        lines[i] = key + "= " + rng.choice(special_tokens)
    elif op == 1 and settable:  # a number scaled, negated or zeroed
        i = rng.choice(settable)
        nums = list(re.finditer(r"-?\d+\.?\d*(e[-+]?\d+)?", lines[i].split("=", 1)[-1]))
        if nums:
            m = rng.choice(nums)
            off = len(lines[i].split("=", 1)[0]) + 1
            v = float(m.group(0))
            new = rng.choice([v * 10 ** rng.randint(-12, 12), -v, 0.0, v + 1e-6 * (abs(v) + 1)])
            lines[i] = lines[i][:off + m.start()] + repr(new) + lines[i][off + m.end():]
    elif op == 2 and len(lines) > 1:  # a line deleted
        del lines[rng.randrange(len(lines))]
    elif op == 3:  # a line duplicated
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
    elif op == 4 and len(lines) > 1:  # two lines swapped
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    elif op == 5:  # a character replaced by a random byte
        t = "\n".join(lines)
        k = rng.randrange(max(1, len(t)))
        return t[:k] + chr(rng.choice([0, 9, 13, 27, 35, 61, 92, 127, 200, rng.randrange(32, 127)])) + t[k + 1:]
    elif op == 6:  # truncated
        t = "\n".join(lines)
        return t[:rng.randrange(max(1, len(t)))]
    elif op == 7 and settable:  # a keyword misspelt
        i = rng.choice(settable)
        lines[i] = lines[i].replace("set", rng.choice(["sett", "set set", "SET", "#set"]), 1)
    else:  # any entry of the whole parameter set, at its default, a scaled default or a token
        path, name, default = rng.choice(entries)
        value = rng.choice([default, rng.choice(special_tokens)])
        try:
            value = rng.choice([value, repr(float(default) * 10 ** rng.randint(-9, 9))])
        except ValueError:
            pass
        block = ["subsection " + s for s in path] + ["set " + name + " = " + value] + ["end"] * len(path)
        lines += block
    return "\n".join(lines)


def repair_state(data):
    """A packing state file: the last 8 bytes are the FNV-1a of the rest."""
    return data[:-8] + struct.pack("<Q", fnv1a(data[:-8]))


def repair_frame(data):
    """A checkpoint file: magic(8) version(4) n_ranks(4) rank(4) step(8) length(8) payload
    checksum(8); the length is set to the payload's and the checksum to the frame's."""
    if len(data) < 44:
        return data
    length = len(data) - 44
    data = data[:28] + struct.pack("<Q", length) + data[36:-8]
    return data + struct.pack("<Q", fnv1a(data))


def mutate_bytes(data, rng, repair):
    data = bytearray(data)
    op = rng.randrange(7)
    n = len(data)
    body_start = 16
    if op == 0:  # bits flipped
        for _ in range(rng.randint(1, 4)):
            k = rng.randrange(n)
            data[k] ^= 1 << rng.randrange(8)
    elif op in (1, 2):  # an aligned word set to a special double or count
        k = body_start + 8 * rng.randrange(max(1, (n - body_start - 8) // 8))
        word = (struct.pack("<d", rng.choice(special_doubles)) if op == 1
                else struct.pack("<Q", rng.choice(special_u64)))
        data[k:k + 8] = word
    elif op == 3:  # truncated
        data = data[:rng.randrange(n)] + data[-8:]
    elif op == 4:  # bytes inserted
        k = rng.randrange(n)
        data[k:k] = bytes(rng.randrange(256) for _ in range(rng.choice([1, 4, 8, 64])))
    elif op == 5:  # a range deleted
        k = rng.randrange(n)
        del data[k:k + rng.choice([1, 8, 64, 512])]
    else:  # a range duplicated
        k = rng.randrange(n)
        data[k:k] = data[k:k + rng.choice([8, 64, 512])]
    data = bytes(data)
    if rng.random() < 0.85:  # most mutations reach past the checksum
        data = repair(data)
    return data


def parameter_entries(frost):
    """(subsection path, entry, default) of every parameter, from --print-parameters prm."""
    out = subprocess.run([frost, "--print-parameters", "prm"], capture_output=True, text=True,
                         env=run_env()).stdout
    path, entries = [], []
    for line in out.split("\n"):
        s = line.strip()
        if s.startswith("subsection "):
            path.append(s[len("subsection "):])
        elif s == "end":
            path.pop()
        elif s.startswith("set "):
            name, _, default = s[4:].partition("=")
            entries.append((tuple(path), name.strip(), default.strip()))
    return entries


def run_env():
    env = dict(os.environ)
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               DEAL_II_NUM_THREADS="1", OMP_NUM_THREADS="1")
    return env


def limit_memory():
    import resource
    resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))


ranks = 1  # --ranks: every run is 'mpirun -np N FROST'


def mpirun_notices(stderr):
    """Splits mpirun's own notices (blocks between lines of dashes: a rank's non-zero exit, a
    signal) off a run's stderr. Returns the rest and whether a notice reports a signal."""
    blocks = re.findall(r"^-{20,}\n.*?^-{20,}\n", stderr, flags=re.S | re.M)
    rest = stderr
    for b in blocks:
        rest = rest.replace(b, "", 1)
    return rest, any("signal" in b for b in blocks)


def run_frost(frost, prm, cwd, timeout, n_ranks=None):
    n_ranks = n_ranks or ranks
    command = [frost, prm] if n_ranks == 1 else ["mpirun", "-np", str(n_ranks), frost, prm]
    # Bytes, decoded here: text mode would turn a carriage return inside a message into a line
    # break.
    p = subprocess.Popen(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         env=run_env(), start_new_session=True, preexec_fn=limit_memory)
    try:
        out, err = p.communicate(timeout=timeout)
        out, err = out.decode(errors="replace"), err.decode(errors="replace")
    except subprocess.TimeoutExpired:
        # The whole process group: mpirun and its ranks.
        os.killpg(p.pid, 9)
        out, err = p.communicate()
        return None, err.decode(errors="replace"), out.decode(errors="replace")
    status = p.returncode
    if n_ranks > 1:
        err, signalled = mpirun_notices(err)
        if signalled:
            status = -9
    return status, err, out


def classify(status, stderr, stdout, output_dir, output_before):
    msgs = [l for l in stderr.split("\n") if l.startswith("frost: ")]
    other = [l for l in stderr.split("\n") if l.strip() and not l.startswith("frost: ")]
    if status is None:
        # Still stepping at the timeout (a mutation that asks for a long run: a late end time, a
        # small step, many cells) or stuck before the first step.
        return "long run" if re.search(r"^Grid: .* ranks: ", stdout, re.M) else "hang"
    if status == 0:
        return "ran" if not msgs else "ran with message"
    if status < 0 or status >= 128 or "internal error" in stderr:
        return "crash"
    if len(msgs) != 1 or other:
        return "unclear message"
    if status == 1 and msgs[0].startswith("frost: error:"):
        now = os.path.exists(output_dir) and sorted(os.listdir(output_dir))
        return "refused" if now == output_before else "refused with output"
    if status in (3, 4, 5, 6) and msgs[0].startswith("frost: stopped:"):
        return "stopped"
    return "unclear message"


def prepare(args, frost, work):
    """The base input of the campaign and a function that writes case k's input into its
    directory and returns the parameter file to run and the output directory before the run."""
    scene = open(base_scene).read()
    if args.kind == "prm":
        entries = parameter_entries(frost)

        def make(k, d, rng):
            open(os.path.join(d, "case.prm"), "w").write(mutate_text(scene, rng, entries))
            return "case.prm", False
        return make

    base = os.path.join(work, "base")
    os.makedirs(base)
    if args.kind == "packing":
        lab = (scene.replace("set Scene = mpm", "set Scene = rve laboratory")
               + "\nsubsection DEM RVE\n  subsection Packing\n    set Save packing to = packing.state\n"
               "  end\nend\nsubsection RVE laboratory\n  set Test = none\nend\n")
        lab = re.sub(r"subsection (Simulation control|Grid|Material points|Material|Mechanics|"
                     r"Hydraulics|Heat transfer|Checkpoint)\n.*?\nend\n", "", lab, flags=re.S)
        open(os.path.join(base, "lab.prm"), "w").write(lab)
        status, err, _ = run_frost(frost, "lab.prm", base, args.timeout)
        assert status == 0, err
        original = open(os.path.join(base, "output-fuzz", "packing.state"), "rb").read()

        def make(k, d, rng):
            open(os.path.join(d, "packing.state"), "wb").write(
                mutate_bytes(original, rng, repair_state))
            open(os.path.join(d, "case.prm"), "w").write(
                scene + "\nsubsection DEM RVE\n  subsection Packing\n"
                "    set Packing file = packing.state\n  end\nend\n")
            return "case.prm", False
        return make

    # checkpoint: the state after 10 steps, restarted and run to step 20
    open(os.path.join(base, "scene.prm"), "w").write(scene)
    status, err, _ = run_frost(frost, "scene.prm", base, args.timeout)
    assert status == 0, err
    saved = os.path.join(base, "output-fuzz", "checkpoint")
    files = sorted(f for f in os.listdir(saved))

    def make(k, d, rng):
        target = os.path.join(d, "output-fuzz", "saved")
        shutil.copytree(saved, target)
        name = rng.choice(files)
        path = os.path.join(target, name)
        data = open(path, "rb").read()
        open(path, "wb").write(mutate_bytes(data, rng, repair_frame))
        open(os.path.join(d, "case.prm"), "w").write(
            scene + "\nsubsection Checkpoint\n  set Restart from = output-fuzz/saved\nend\n")
        open(os.path.join(d, "mutated"), "w").write(name + "\n")
        return "case.prm", True
    return make


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("frost")
    ap.add_argument("--kind", choices=["prm", "packing", "checkpoint"], required=True)
    ap.add_argument("-n", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--work", default=None)
    ap.add_argument("--keep", default=None)
    ap.add_argument("--first", type=int, default=0, help="first case number (to rerun one)")
    ap.add_argument("--ranks", type=int, default=1,
                    help="MPI ranks per run (mpirun -np N); a run that times out on N ranks and "
                    "not on one is a hang")
    args = ap.parse_args()
    global ranks
    ranks = args.ranks
    frost = os.path.abspath(args.frost)
    work = os.path.abspath(args.work or "/tmp/frost-mutate-" + args.kind)
    keep = os.path.abspath(args.keep or os.path.join(work, "failures"))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    make = prepare(args, frost, work)

    def one(k):
        rng = random.Random(args.seed * 1000003 + k)
        d = os.path.join(work, "case-%04d" % k)
        os.makedirs(d)
        prm, keeps_output_dir = make(k, d, rng)
        out = os.path.join(d, "output-fuzz")
        before = os.path.exists(out) and sorted(os.listdir(out))
        status, err, stdout = run_frost(frost, prm, d, args.timeout)
        result = classify(status, err, stdout, out, before)
        if result in ("long run", "hang") and ranks > 1:
            # A long run or ranks waiting for each other: the same input on one rank tells.
            if not keeps_output_dir:
                shutil.rmtree(out, ignore_errors=True)
            one_rank = run_frost(frost, prm, d, args.timeout, 1)[0]
            if one_rank is not None:
                result = "hang"
        if result not in ("ran", "refused", "stopped", "long run"):
            os.makedirs(keep, exist_ok=True)
            kd = os.path.join(keep, "case-%04d" % k)
            shutil.rmtree(os.path.join(d, "output-fuzz", "checkpoint"), ignore_errors=True)
            shutil.copytree(d, kd, dirs_exist_ok=True)
            open(os.path.join(kd, "stderr"), "w").write(err)
        first = next((l for l in err.split("\n") if l.startswith("frost: ")), "")
        shutil.rmtree(d, ignore_errors=True)
        return k, result, status, first

    counts, failures, messages = {}, [], {}
    with ThreadPoolExecutor(args.jobs) as pool:
        for k, result, status, first in pool.map(one, range(args.first, args.first + args.n)):
            counts[result] = counts.get(result, 0) + 1
            if result not in ("ran", "refused", "stopped", "long run"):
                failures.append((k, result, status, first))
            else:
                key = re.sub(r"'[^']*'", "'...'", first)[:90]
                messages[key] = messages.get(key, 0) + 1
    print("Mutation campaign: %d mutated %s inputs, seed %d, %d rank%s per run"
          % (args.n, args.kind, args.seed, ranks, "" if ranks == 1 else "s"))
    print("%-20s %6s" % ("outcome", "runs"))
    for r in ["ran", "refused", "stopped", "long run", "crash", "hang", "unclear message",
              "refused with output", "ran with message"]:
        if r in counts:
            print("%-20s %6d" % (r, counts[r]))
    print("distinct messages: %d; most frequent:" % len(messages))
    for m, c in sorted(messages.items(), key=lambda x: -x[1])[:12]:
        print("  %5d  %s" % (c, m))
    for k, result, status, first in failures:
        print("FAILED case %d: %s (exit %s) %s" % (k, result, status, first[:150]))
    if failures:
        print("failing inputs kept in", keep)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
