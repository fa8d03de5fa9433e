#!/usr/bin/python3
"""Full-disk campaign: the quickstart writes its results to a small tmpfs; once its first
checkpoint is on disk, a filler file takes all but a little of the space, so that a later write
fails with ENOSPC. Two cases:
  checkpoint  a checkpoint every 40 steps: room for the probe rows (written every step) but not
              for the next checkpoint;
  results     a checkpoint every 1000 steps and no room at all: a probe row or a VTU file fails
              long before the next checkpoint is due.
Each must stop with one message naming the file and the reason and exit 5; the previous
checkpoint must survive, and a restart from it (on a disk with room) must finish with the
probes.csv of an uninterrupted run, bitwise.

  contrib/faults/full_disk.py FROST [--work DIR]

Needs to mount a tmpfs (root, or a container that allows it); says so and exits 77 otherwise.
"""

import argparse
import os
import shutil
import subprocess
import sys
import time

from quickstart_runs import checkpoint_step, scene, start


def run(frost, cwd, text, name, wait=True):
    p = start(frost, cwd, text, name)
    if wait:
        err = p.communicate()[1]
        return p.returncode, err
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frost")
    ap.add_argument("--work", default="/tmp/frost-full-disk")
    args = ap.parse_args()
    frost = os.path.abspath(args.frost)
    work = os.path.abspath(args.work)
    mnt = os.path.join(work, "small-disk")
    subprocess.run(["umount", mnt], stderr=subprocess.DEVNULL)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(mnt)

    # The uninterrupted runs, with the campaign's checkpoint intervals (writing one restarts
    # the AMG hierarchy).
    reference = {}
    for interval in (40, 1000):
        whole = "whole-%d" % interval
        status, err = run(frost, work, scene(whole, interval, None, 5e-4), whole + ".prm")
        if status != 0:
            print("the uninterrupted run failed:", err)
            return 1
        reference[interval] = open(os.path.join(work, whole, "probes.csv"), "rb").read()
    size = sum(os.path.getsize(os.path.join(work, "whole-40", "checkpoint", f))
               for f in os.listdir(os.path.join(work, "whole-40", "checkpoint")))
    print("checkpoint: %.1f MB" % (size / 1e6))

    ok = True
    print("%-11s %5s %-16s %-22s %s" % ("case", "exit", "checkpoint kept", "restart finishes",
                                          "message"))
    for case, headroom, interval in (("checkpoint", size // 2, 40), ("results", 0, 1000)):
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%d" % (4 * size + (64 << 20)),
                           "tmpfs", mnt], stderr=subprocess.DEVNULL).returncode != 0:
            print("full_disk.py: cannot mount a tmpfs here (needs root); skipped")
            return 77
        p = run(frost, mnt, scene("out", interval, None, 5e-4), "scene.prm", wait=False)
        try:
            ckpt = os.path.join(mnt, "out", "checkpoint")
            while p.poll() is None and not os.path.exists(os.path.join(ckpt, "header.bin")):
                time.sleep(0.001)
            st = os.statvfs(mnt)
            free = st.f_bavail * st.f_frsize
            fd = os.open(os.path.join(mnt, "filler"), os.O_WRONLY | os.O_CREAT)
            try:
                left = max(0, free - headroom)
                while left > 0:
                    left -= os.write(fd, b"\0" * min(left, 1 << 20))
                while headroom == 0:  # the last blocks too
                    os.write(fd, b"\0" * 4096)
            except OSError:
                pass
            os.close(fd)
            err = p.communicate()[1]
            messages = [l for l in err.split("\n") if l.startswith("frost: ")]
            kept = os.path.exists(os.path.join(ckpt, "header.bin"))
            step = checkpoint_step(ckpt) if kept else None
            # The kept checkpoint, moved to a disk with room, finishes the run.
            same = False
            if kept:
                shutil.rmtree(os.path.join(work, "resumed"), ignore_errors=True)
                shutil.copytree(os.path.join(mnt, "out"), os.path.join(work, "resumed"))
                rs, rerr = run(frost, work,
                               scene("resumed", interval, "resumed/checkpoint", 5e-4),
                               "resumed.prm")
                final = os.path.join(work, "resumed", "probes.csv")
                same = rs == 0 and open(final, "rb").read() == reference[interval]
            # The file that failed: the checkpoint in the first case, a result in the second.
            names_it = messages and (("writing the checkpoint" in messages[0]) ==
                                     (case == "checkpoint"))
            good = (p.returncode == 5 and len(messages) == 1 and "No space left" in messages[0]
                    and names_it and kept and same)
            ok = ok and good
            print("%-11s %5d %-16s %-22s %s" % (case, p.returncode,
                                                  "step %d" % step if kept else "NO",
                                                  "bitwise same probes" if same else "NO",
                                                  messages[0] if messages else err.strip()[:200]))
        finally:
            if p.poll() is None:
                p.kill()
                p.wait()
            subprocess.run(["umount", mnt])
    print("campaign:", "passed" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
