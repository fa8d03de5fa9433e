"""What the fault campaigns share: the quickstart as a scene with checkpoints, Frost started in
a process group of its own, and the step a checkpoint holds."""

import os
import struct
import subprocess

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
quickstart = os.path.join(root, "examples", "quickstart", "quickstart.prm")


def env():
    e = dict(os.environ)
    e.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return e


def scene(out, interval, restart=None, probe_interval=None):
    """The quickstart writing to @p out, with a checkpoint every @p interval steps, restarted
    from @p restart if given, with probes every @p probe_interval s if given."""
    return (open(quickstart).read()
            + "\nsubsection Checkpoint\n  set Interval = %d\n" % interval
            + ("  set Restart from = %s\n" % restart if restart else "") + "end\n"
            + "subsection Output\n  set Directory = %s\n  set Progress = false\n" % out
            + ("  set Probe interval = %g\n" % probe_interval if probe_interval else "")
            + "  set Timer summary = false\nend\n")


def start(frost, cwd, text, name, ranks=1):
    """Writes @p text to CWD/@p name and starts Frost on it (under mpirun with @p ranks > 1) in
    a process group of its own, which os.killpg takes down whole: mpirun and every rank."""
    path = os.path.join(cwd, name)
    open(path, "w").write(text)
    command = [frost, path] if ranks == 1 else ["mpirun", "-np", str(ranks), frost, path]
    return subprocess.Popen(command, cwd=cwd, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, env=env(),
                            start_new_session=True)


def checkpoint_step(directory):
    """The step of a checkpoint directory's header (magic 8, version 4, n_ranks 4, rank 4)."""
    with open(os.path.join(directory, "header.bin"), "rb") as f:
        return struct.unpack("<Q", f.read(28)[20:28])[0]
