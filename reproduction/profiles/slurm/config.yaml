# Snakemake 7 profile for a Slurm cluster (reproduction/README.md, "On a cluster"):
#   snakemake -s reproduction/Snakefile --profile reproduction/profiles/slurm \
#             --config profile=study build=$PWD/build-repro
# Every simulation is one Slurm job with the rule's threads as CPUs and its `runtime`
# (minutes, from the run's worst case) as the time limit. Inside a Slurm job each run
# stops itself 10 min before that limit (campaign.py simulate --job-minutes: a study
# frame interval may still run, and Slurm's SIGKILL follows its SIGTERM after KillWait,
# ~30 s), with its checkpoint stored; the next submission continues it.
# Add your partition and account here (slurm_partition=NAME, slurm_account=NAME) or
# with --default-resources on the command line.
slurm: true
jobs: 64
keep-going: true
rerun-triggers: mtime
latency-wait: 60
printshellcmds: true
default-resources:
  - runtime=60
  - mem_mb=1000
