#!/usr/bin/python3
"""A run stopped by SIGTERM (a scheduler, Ctrl-C) continues from its stored checkpoint on a
fresh work directory (a fresh clone with the same build) and ends with the same stored
results, byte for byte, as the same run uninterrupted; inside a Slurm job a run stops
at the job's time limit (ctest reproduction_resume).

  resume_test.py BUILD_DIR SCRATCH"""

import gzip
import os
import shutil
import signal
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
build, scratch = sys.argv[1:3]
RUN = "shear_P300_I0.020"  # a quick-profile shear cell: 1850 particles, 0.04-0.05 s
shutil.rmtree(scratch, ignore_errors=True)


def start(name, *extra, env=None):
    cmd = ["/usr/bin/python3", os.path.join(REPO, "reproduction", "campaign.py"), "simulate", "--profile", "quick",
           "--bindir", build, "--run", RUN, "--work", os.path.join(scratch, name, "work"),
           "--results", os.path.join(scratch, name, "results")] + list(extra)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=dict(os.environ, **(env or {})))


def finish(p):
    print(p.communicate()[0])
    return p.returncode


def simulate(name, *extra, env=None):
    return finish(start(name, *extra, env=env))


def stored(name, file):
    path = os.path.join(scratch, name, "results", RUN, file)
    with (gzip.open(path) if file.endswith(".gz") else open(path, "rb")) as f:
        return f.read()


failures = []
uninterrupted = start("a")  # beside the rest (2 cores)
# Inside a Slurm job the rule's runtime is the limit (--job-minutes; 0.6 s here).
in_slurm = start("c", "--job-minutes", "0.01", env={"SLURM_JOB_ID": "1"})
# Stopped as a scheduler stops it (SIGTERM to the driver) once its first chunk's
# checkpoint is stored: the run stops at its next frame, or, if the executable had only
# just started, without a new checkpoint; either way the stored one continues it.
res_b = os.path.join(scratch, "b", "results", RUN)
stopped = start("b")
while not os.path.exists(os.path.join(res_b, "checkpoint.tar.xz")) and stopped.poll() is None:
    time.sleep(0.2)
stopped.send_signal(signal.SIGTERM)
rc = finish(stopped)
if rc != 75:
    failures.append("the stopped run exited with %d, not 75 (unfinished)" % rc)
if not os.path.exists(os.path.join(res_b, "checkpoint.tar.xz")) or os.path.exists(os.path.join(res_b, "done.json")):
    failures.append("the stopped run has no stored checkpoint, or claims to be done")
shutil.rmtree(os.path.join(scratch, "b", "work"))  # a fresh clone: only the stored results
if simulate("b") != 0:
    failures.append("the continued run failed")
if finish(uninterrupted) != 0:
    failures.append("the uninterrupted run failed")
if os.path.exists(os.path.join(res_b, "checkpoint.tar.xz")):
    failures.append("the finished run still stores a checkpoint")
for f in ("series.csv.gz", "frame_profiles.csv.gz", "config.toml", "done.json"):
    try:
        if stored("a", f) != stored("b", f):
            failures.append("%s differs between the uninterrupted and the continued run" % f)
    except OSError as e:
        failures.append(str(e))
rc = finish(in_slurm)
if rc != 75 or os.path.exists(os.path.join(scratch, "c", "results", RUN, "done.json")):
    failures.append("inside a Slurm job the run did not stop at its time limit (exit %d)" % rc)
if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
print("stopped, continued from the stored checkpoint on a fresh work directory: same results")
