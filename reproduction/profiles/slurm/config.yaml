# Snakemake 7 profile for a Slurm cluster (reproduction/README.md, "On a cluster"):
#   snakemake -s reproduction/Snakefile --profile reproduction/profiles/slurm \
#             --config profile=study build=$PWD/build-repro
# Every simulation is one Slurm job with the rule's threads as CPUs and its `runtime`
# (minutes, from the run's worst case) as the time limit; Slurm's SIGTERM at the limit
# stops the run at its next frame with a checkpoint, and the next submission continues it.
# Set your partition/account here or with --default-resources on the command line.
slurm: true
jobs: 64
keep-going: true
rerun-triggers: mtime
latency-wait: 60
printshellcmds: true
default-resources:
  - slurm_partition=""
  - slurm_account=""
  - runtime=60
  - mem_mb=1000
