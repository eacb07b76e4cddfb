#!/usr/bin/python3
"""Dry run of the campaign workflow for one profile (ctest reproduction_dry_run_*):
Snakemake must plan one simulate job per run of the profile, every analysis step, the
block fits and the report; with --slurm also through reproduction/profiles/slurm.

  dry_run_test.py PROFILE BUILD_DIR SCRATCH [--slurm]"""

import os
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
profile, build, scratch = sys.argv[1:4]
slurm = "--slurm" in sys.argv[4:]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
names = subprocess.run(["/usr/bin/python3", os.path.join(REPO, "reproduction", "campaign.py"), "list", "--names",
                        "--profile", profile, "--bindir", build], capture_output=True, text=True, check=True)
runs = names.stdout.split()
cmd = ["snakemake", "-s", os.path.join(REPO, "reproduction", "Snakefile"), "-n", "--directory", scratch,
       "--config", "profile=" + profile, "build=" + build, "work=" + os.path.join(scratch, "work"),
       "results=" + os.path.join(scratch, "results")]
if slurm:
    cmd += ["--profile", os.path.join(REPO, "reproduction", "profiles", "slurm")]
else:
    cmd += ["--cores", "2"]
out = subprocess.run(cmd, capture_output=True, text=True)
text = out.stdout + out.stderr
failures = []
if out.returncode != 0:
    failures.append("snakemake -n exited with %d" % out.returncode)
for r in runs:
    if "run=%s" % r not in text:
        failures.append("no simulate job for run %s" % r)
for rule in ("analyze_shear", "analyze_other", "block_fits", "report"):
    if "rule %s:" % rule not in text and "localrule %s:" % rule not in text:
        failures.append("no %s job" % rule)
if len(runs) < 9:
    failures.append("only %d runs in profile %s" % (len(runs), profile))
if failures:
    print(text)
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
print("%s dry run%s: %d simulations planned, analysis, block fits and report" % (
    profile, " (slurm profile)" if slurm else "", len(runs)))
