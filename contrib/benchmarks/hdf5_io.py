#!/usr/bin/python3
"""Output and checkpoint costs of the two formats (issue 21), on the quickstart and on the paper's
freeze-thaw scene (examples/freeze_thaw/medium.prm: 10,800 points, each with a 420-grain RVE).

Each case runs the example's scene for a few steps around t = 0, with its preparation stage
shortened (the points, the RVEs and the grid are those of the full run from the start, so a
checkpoint or an output costs what it costs in the full run) and measures:
- field output: the size of one output (grid and points, all ranks) and the wall time of the
  timer's 'field output' section per output, for Output/Format = vtu and hdf5, and the size after
  h5repack compressed the .h5 files (deal.II 9.4 writes them uncompressed); for the quickstart
  also over its whole run, whose fields are not the nearly uniform ones of the start;
- checkpoint: its size, the wall time of writing it (the timer's 'checkpoint' section), of
  reading and of restoring it (the restarted run's report), for Checkpoint/Format = binary, hdf5
  and hdf5 with zlib level 1;
- peak memory: the largest resident set of the run (/usr/bin/time -v) with one checkpoint,
  against the same run without one: the difference is what the checkpoint costs; and that of
  the run restarted from it (for the paper's case, with one checkpoint at step 10 of 20, the
  run doc/freeze_thaw.md measured at 2.22 GB with the binary format).

usage: hdf5_io.py [--cases quickstart,paper] [--ranks N] [--out FILE]
Writes the table to FILE (default contrib/benchmarks/results/hdf5_io.txt) and to the screen.
Runs one case at a time; do not run it beside a build or another benchmark.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
frost = os.path.join(root, "build", "frost")

cases = {
    # name: (example file, start and end time, checkpoint interval in steps)
    "quickstart": ("examples/quickstart/quickstart.prm", -0.0025, 0.0025, 5),  # 10 steps, 1 checkpoint
    "paper": ("examples/freeze_thaw/medium.prm", -0.002, 0.002, 10),           # 20 steps, 1 checkpoint
}


def run(work, name, example, start, end, checkpoint, output_format, ranks, restart=None,
        output_interval=0):
    """Runs the case in WORK/NAME; returns (log, max RSS in kB)."""
    directory = os.path.join(work, name)
    prm = os.path.join(work, name + ".prm")
    with open(prm, "w") as f:
        f.write(f"include {os.path.join(root, example)}\n")
        f.write(f"subsection Simulation control\n  set Start time = {start}\n"
                f"  set End time = {end}\nend\n")
        f.write("subsection Output\n  set Directory = " + directory + "\n  set Overwrite = true\n"
                f"  set Output interval = {output_interval}\n  set Format = {output_format}\n"
                "  set Progress = false\n  set Timer summary = true\nend\n")
        f.write("subsection Checkpoint\n" + checkpoint +
                (f"  set Restart from = {restart}\n" if restart else "") + "end\n")
    command = ["/usr/bin/time", "-v"]
    if ranks > 1:
        command += ["mpirun", "-np", str(ranks)]
    command += [frost, prm]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(command, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"{name} failed ({p.returncode}):\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    return p.stdout, rss


def section(log, name):
    """(calls, wall seconds) of a timer section."""
    m = re.search(r"\|\s*" + name + r"\s*\|\s*(\d+)\s*\|\s*([0-9.e+-]+)s", log)
    return (int(m.group(1)), float(m.group(2))) if m else (0, 0.0)


def size_of(paths):
    return sum(os.path.getsize(p) for p in paths)


def full_output(work, example, ranks, say):
    """The field output of the whole quickstart (t = -0.05 to 1 s, an output every 0.125 s), whose
    fields vary as in any run, in both formats: all its files, per output."""
    say("whole run (t = -0.05 to 1 s):")
    for fmt in ("vtu", "hdf5"):
        name = "full_" + fmt
        log, _ = run(work, name, example, -0.05, 1, "  set Interval = 0\n", fmt, ranks,
                     output_interval=0.125)
        d = os.path.join(work, name)
        files = [os.path.join(d, f) for f in os.listdir(d)
                 if re.match(r"(solution|particles)[-.]", f)]
        calls, wall = section(log, "field output")
        line = (f"  output {fmt:5s}: {size_of(files) / 1e6:9.2f} MB in {len(files)} files for "
                f"{calls} outputs, {size_of(files) / 1e6 / max(calls, 1):7.3f} MB and "
                f"{wall / max(calls, 1):7.3f} s per output")
        if fmt == "hdf5" and shutil.which("h5repack"):
            packed = 0
            for f in files:
                if f.endswith(".h5"):
                    subprocess.run(["h5repack", "-f", "SHUF", "-f", "GZIP=1", f, f + ".packed"],
                                   check=True)
                    packed += os.path.getsize(f + ".packed")
                else:
                    packed += os.path.getsize(f)
            line += f"; {packed / 1e6:.2f} MB after h5repack -f SHUF -f GZIP=1"
        say(line)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cases", default="quickstart,paper")
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--out", default=os.path.join(here, "results", "hdf5_io.txt"))
    args = parser.parse_args()
    lines = [f"# contrib/benchmarks/hdf5_io.py --cases {args.cases} --ranks {args.ranks}"]

    def say(s):
        print(s, flush=True)
        lines.append(s)

    for case in args.cases.split(","):
        example, start, end, interval = cases[case]
        work = tempfile.mkdtemp(prefix="frost_hdf5_io_", dir=os.environ.get("TMPDIR", "/tmp"))
        say(f"\n## {case}: {example} from t = {start} to {end} s on {args.ranks} rank(s)")
        # The field output: initial and final state, both formats, no checkpoint.
        base_rss = {}
        for fmt in ("vtu", "hdf5"):
            log, rss = run(work, "out_" + fmt, example, start, end, "  set Interval = 0\n", fmt, args.ranks)
            base_rss[fmt] = rss
            d = os.path.join(work, "out_" + fmt)
            first = [os.path.join(d, f) for f in os.listdir(d)
                     if re.match(r"(solution|particles)-00000[.]", f)]
            calls, wall = section(log, "field output")
            say(f"output {fmt:5s}: {size_of(first) / 1e6:9.2f} MB per output "
                f"({len(first)} files), {wall / max(calls, 1):7.3f} s per output "
                f"({calls} outputs), peak memory {rss / 1e6:.3f} GB")
            if fmt == "hdf5" and shutil.which("h5repack"):
                # deal.II 9.4 writes the .h5 files uncompressed; h5repack (hdf5-tools) compresses
                # them afterwards, and they stay readable by ParaView, h5py and the .xdmf.
                packed = []
                for f in first:
                    out = f + ".packed"
                    subprocess.run(["h5repack", "-f", "SHUF", "-f", "GZIP=1", f, out], check=True)
                    packed.append(out)
                say(f"output hdf5 after 'h5repack -f SHUF -f GZIP=1': "
                    f"{size_of(packed) / 1e6:9.2f} MB per output")
        # The checkpoint: written once, then a restart from it.
        for label, settings in (("binary", "  set Format = binary\n"),
                                ("hdf5", "  set Format = hdf5\n"),
                                ("hdf5+zlib1", "  set Format = hdf5\n  set Compression level = 1\n")):
            name = "ck_" + label.replace("+", "_")
            log, rss = run(work, name, example, start, end, f"  set Interval = {interval}\n" + settings,
                           "vtu", args.ranks)
            saved = os.path.join(work, name, "checkpoint")
            files = [os.path.join(dp, f) for dp, _, fs in os.walk(saved) for f in fs]
            calls, wall = section(log, "checkpoint")
            size = size_of(files)
            moved = os.path.join(work, name + "_saved")
            shutil.move(saved, moved)
            rlog, restart_rss = run(work, name + "_restart", example, start, end, settings, "vtu", args.ranks,
                          restart=moved)
            m = re.search(r"Checkpoint read in ([0-9.e+-]+) s, state restored in ([0-9.e+-]+) s",
                          rlog)
            say(f"checkpoint {label:10s}: {size / 1e6:9.2f} MB, written in "
                f"{wall / max(calls, 1):7.3f} s, read in {float(m.group(1)):7.3f} s, restored in "
                f"{float(m.group(2)):7.3f} s; peak memory {rss / 1e6:.3f} GB "
                f"(+{(rss - base_rss['vtu']) / 1e6:.3f} GB over the run without a checkpoint), "
                f"restarted run {restart_rss / 1e6:.3f} GB")
        if case == "quickstart":
            full_output(work, example, args.ranks, say)
        shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
