#!/usr/bin/python3
"""kill -9 campaign: a reduced freeze-thaw run (the quickstart, with a checkpoint every 40 steps)
is killed with SIGKILL at N seeded random moments, some of them while a checkpoint is being
written, and restarted from its last checkpoint each time; the final probes.csv must be bitwise
that of an uninterrupted run. Across the campaign, copies of the checkpoints, corrupted and
truncated, must be refused.

  contrib/faults/kill_restart.py FROST [-n 20] [--seed 1] [--interval 40] [--ranks N] [--work DIR]

With --ranks N every run is 'mpirun -np N FROST', killed with its ranks (one process group).

Prints one row per kill and a verdict; exit status 0 when every check held.
"""

import argparse
import os
import random
import shutil
import signal
import sys
import time

from quickstart_runs import checkpoint_step, scene, start

ranks = 1


def start_run(frost, work, text, name):
    return start(frost, work, text, name, ranks)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frost")
    ap.add_argument("-n", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--interval", type=int, default=40)
    ap.add_argument("--work", default="/tmp/frost-kill-campaign")
    ap.add_argument("--ranks", type=int, default=1)
    args = ap.parse_args()
    global ranks
    ranks = args.ranks
    frost = os.path.abspath(args.frost)
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rng = random.Random(args.seed)
    ok = True

    # The uninterrupted run, with the same checkpoints (writing one restarts the AMG hierarchy).
    t0 = time.time()
    p = start_run(frost, work, scene("whole", args.interval), "whole.prm")
    err = p.communicate()[1]
    wall = time.time() - t0
    if p.returncode != 0:
        print("the uninterrupted run failed:", err)
        return 1
    reference = open(os.path.join(work, "whole", "probes.csv"), "rb").read()
    print("uninterrupted run: %.1f s, probes.csv %d bytes" % (wall, len(reference)))

    # The interrupted one.
    out = os.path.join(work, "killed")
    ckpt = os.path.join(out, "checkpoint")
    print("%4s %10s %-22s %-28s %s" % ("kill", "after [s]", "moment", "restarted from", "note"))
    kills, during, hits, restarts, chains = 0, 0, 0, 0, 0
    restart, done = None, 0.0  # the checkpoint to restart from, and the fraction of the run it holds
    while True:
        p = start_run(frost, work, scene("killed", args.interval, restart), "killed.prm")
        if kills == args.n:
            err = p.communicate()[1]
            if p.returncode != 0:
                print("the last restart failed:", err.strip())
                ok = False
            break
        t_start = time.time()
        in_checkpoint = rng.random() < 0.4
        note = ""
        tmp = ckpt + ".tmp"

        def fresh():
            """A checkpoint being written by this run: a .tmp directory created after its start
            (one left by an earlier kill does not count)."""
            try:
                return os.stat(tmp).st_ctime > t_start
            except OSError:
                return False
        if in_checkpoint:
            # Wait for a checkpoint being written, then kill within it.
            delay = rng.choice([0.0, 0.0005, 0.002, 0.005, 0.01])
            while p.poll() is None and not fresh():
                time.sleep(0.0002)
            if delay:
                time.sleep(delay)
            moment = "in a checkpoint +%gms" % (1000 * delay)
        else:
            time.sleep(rng.uniform(0.3, max(0.5, 0.9 * (1 - done) * wall)))
            moment = "anywhere"
        if p.poll() is not None:
            err = p.communicate()[1]
            same = open(os.path.join(out, "probes.csv"), "rb").read() == reference
            print("%4s %10s %-22s the run ended before the kill (exit %d), probes.csv %s; "
                  "a new chain starts" % ("-", "-", moment, p.returncode,
                                          "bitwise the same" if same else "DIFFERENT"))
            ok = ok and p.returncode == 0 and same
            chains += 1
            shutil.rmtree(out, ignore_errors=True)
            restart, done = None, 0.0
            continue
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        kills += 1
        during += in_checkpoint
        hit = fresh()
        hits += hit
        note += "write interrupted; " if hit else ""
        after = time.time() - t_start
        if os.path.exists(os.path.join(ckpt, "header.bin")):
            restart = ckpt
            where = "step %d" % checkpoint_step(ckpt)
            done = checkpoint_step(ckpt) / 2100.0  # the quickstart's steps
        elif os.path.exists(os.path.join(ckpt + ".tmp", "header.bin")) or os.path.exists(ckpt + ".old"):
            restart = ckpt  # the reader recovers the interrupted swap
            where = "interrupted swap"
        else:
            restart, done = None, 0.0
            where = "(none yet: afresh)"
        if restart:
            restarts += 1
            # A corrupted and a truncated copy of this checkpoint are refused.
            if os.path.isdir(ckpt):
                for kind in ("corrupted", "truncated"):
                    bad = os.path.join(work, "bad-" + kind)
                    shutil.rmtree(bad, ignore_errors=True)
                    shutil.copytree(ckpt, bad)
                    victim = os.path.join(bad, rng.choice(sorted(os.listdir(bad))))
                    data = bytearray(open(victim, "rb").read())
                    if kind == "corrupted":
                        data[rng.randrange(len(data))] ^= 0x20
                    else:
                        data = data[: rng.randrange(len(data))]
                    open(victim, "wb").write(bytes(data))
                    q = start_run(frost, work, scene("bad-out", args.interval, bad), "bad.prm")
                    qerr = q.communicate()[1]
                    shutil.rmtree(os.path.join(work, "bad-out"), ignore_errors=True)
                    if q.returncode != 1 or "cannot be used" not in qerr:
                        ok = False
                        note += "%s copy NOT refused (exit %d) " % (kind, q.returncode)
                    else:
                        note += "%s refused " % kind
        print("%4d %10.2f %-22s %-28s %s" % (kills, after, moment, where, note))

    final = os.path.join(out, "probes.csv")
    same = os.path.exists(final) and open(final, "rb").read() == reference
    ok = ok and same
    print("%d kills (%d aimed at a checkpoint being written, %d of them interrupted its write), "
          "%d restarts from a checkpoint, %d chains completed before the last"
          % (kills, during, hits, restarts, chains))
    print("final probes.csv bitwise that of the uninterrupted run:", "yes" if same else "NO")
    print("campaign:", "passed" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
