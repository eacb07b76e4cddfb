#!/usr/bin/python3
"""The campaign's steps, one subcommand each; Snakemake (reproduction/Snakefile) calls
them, reproduction/run.sh calls Snakemake (reproduction/README.md).

  campaign.py list      --profile P --bindir B             the runs and their --set keys
  campaign.py simulate  --profile P --run NAME ...          one run (resumable, --deadline)
  campaign.py analyze   --profile P --group G ...           dilatant-analyze over a group's frames
  campaign.py block-fits --profile P --group G ...          fits + block bootstrap from stored profiles
  campaign.py status    --profile P --bindir B [--doc F]   each run's state (what has run, what is left)
  campaign.py reopen    --profile P --bindir B --run NAME  a run that finished drifting records on
  campaign.py interim   --profile P --bindir B --figdir D  the figures from the finished runs, mid-campaign
  campaign.py report    --profile P ...                     constants, figures, report.md
"""

import argparse
import os
import signal
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from pipeline import analysis, profile_fits, runs as runlist, simulate, status_doc, store  # noqa: E402

T0 = time.time()


def log(msg):
    print("[%7.1f s] %s" % (time.time() - T0, msg), flush=True)


def resolved_runs(profile, bindir):
    return runlist.resolved_campaign(profile, bindir)


def cmd_list(a):
    for r in resolved_runs(a.profile, a.bindir):
        if a.names:
            print(r["name"])
        else:
            print("%-22s %-28s %7d  %s" % (r["name"], r["exe"], r["particles"],
                                          " ".join("%s=%s" % kv for kv in r["sets"].items())))
    return 0


def cmd_simulate(a):
    def on_signal(signum, frame):
        log("signal %d: the run stops at its next frame with a checkpoint" % signum)
        simulate.STOP_REQUESTED[0] = True

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    run = runlist.by_name(resolved_runs(a.profile, a.bindir)).get(a.run)
    if run is None:
        sys.exit("campaign.py simulate: no run %r in profile %s (see campaign.py list)" % (a.run, a.profile))
    deadline = a.deadline
    limit = a.max_wall_seconds
    if limit is None and a.job_minutes and os.environ.get("SLURM_JOB_ID"):
        limit = 60 * a.job_minutes  # inside a Slurm job: its time limit (the rule's runtime)
    if limit:
        deadline = min(deadline or float("inf"), time.time() + limit)
    try:
        return simulate.simulate(run, os.path.join(a.work, "runs", a.run), os.path.join(a.results, a.run),
                                 a.bindir, a.threads_per_run, deadline, a.margin, log)
    except simulate.RunFailed as e:
        log("%s FAILED: %s" % (a.run, e))
        return 1


def cmd_analyze(a):
    runs = resolved_runs(a.profile, a.bindir)
    analysis.analyze_group(a.group, runs, a.bindir, a.work, a.results, a.bootstrap, a.threads, log)
    return 0


def cmd_block_fits(a):
    runs = resolved_runs(a.profile, a.bindir)
    names = analysis.group_runs(a.group, runs)
    import tomllib

    with open(os.path.join(a.results, names[0], "config.toml"), "rb") as f:
        density = tomllib.load(f)["material"]["density"]
    out = profile_fits.block_fits(names, a.results, density, layered=a.group != "hopper", replicates=a.bootstrap)
    out["group"] = a.group
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    store.save_json(a.out, out)
    f = out["fits"]
    log("block fits %s: %s" % (a.group, ", ".join("%s %.4g +- %.2g" % (k, v["value"], v["block_bootstrap_se"] or 0)
                                                  for k, v in f.items())))
    return 0


def cmd_status(a):
    """Each run's state from the stored results: what has run and what is left; with
    --doc, that and the finished runs' branch and convention tables written into the
    document's campaign-status block (pipeline/status_doc.py)."""
    runs = resolved_runs(a.profile, a.bindir)
    if not a.doc:
        print("\n".join(status_doc.run_table(runs, a.results)))
        return 0
    try:
        status_doc.write(a.doc, runs, a.results)
    except (OSError, ValueError) as e:
        sys.exit("campaign.py status --doc: %s" % e)
    log("campaign status written into %s" % a.doc)
    return 0


def cmd_reopen(a):
    """A run that finished while its recording drifted (its start had moved on by the
    profile's slide_max, or it finished before the recording was judged as a whole):
    records on from its final checkpoint, sliding again up to slide_max from now."""
    res = os.path.join(a.results, a.run)
    st = store.load_json(os.path.join(res, "state.json"))
    final = os.path.join(res, store.FINAL_CHECKPOINT)
    if not st or st.get("phase") != "done":
        sys.exit("campaign.py reopen: %s has not finished (%s)" % (a.run, os.path.join(res, "state.json")))
    if st.get("record_check", {}).get("ok", True):
        sys.exit("campaign.py reopen: %s finished stationary: nothing to continue" % a.run)
    if not os.path.exists(final):
        sys.exit("campaign.py reopen: %s has no %s to continue from" % (a.run, final))
    for k in ("t_end", "record_check", "autocorr_time", "mean_phi_se", "frames_recorded", "steps", "wall_total",
              "particle_steps_per_s", "particles"):
        st.pop(k, None)
    st.update(phase="record", slid=0.0, reopened=st.get("reopened", 0) + 1)
    # The work directory's checkpoint is that same final one when it is there; else
    # (another machine) the stored one is unpacked by the next simulate.
    os.replace(final, os.path.join(res, store.CHECKPOINT))
    store.save_json(os.path.join(res, "state.json"), st)
    os.remove(os.path.join(res, "done.json"))
    log("%s: reopened at %.2f s simulated (recording from %.2f s); run the campaign to continue it" % (
        a.run, st["t_steady"] + st["t_recorded"], st["t_steady"]))
    return 0


def cmd_report(a):
    return analysis.report(a.profile, resolved_runs(a.profile, a.bindir), a.work, a.results, a.docdir, log)


def cmd_interim(a):
    groups = analysis.interim(resolved_runs(a.profile, a.bindir), a.work, a.results, a.figdir, log)
    return 0 if groups else 1


def parser():
    ap = argparse.ArgumentParser(description="dilatant reproduction campaign steps (reproduction/README.md)")
    sub = ap.add_subparsers(dest="command", required=True)

    def common(p):
        p.add_argument("--profile", required=True, choices=runlist.PROFILES)
        p.add_argument("--bindir", required=True,
                       help="build directory (BUILD/scenarios, BUILD/analysis) or a directory of the executables")
        p.add_argument("--work", default=None, help="work directory (frames; default reproduction/out/PROFILE)")
        p.add_argument("--results", default=None, help="stored results (default reproduction/results/PROFILE)")
        return p

    p = common(sub.add_parser("list", help="the runs of a profile"))
    p.add_argument("--names", action="store_true", help="names only")
    p.set_defaults(func=cmd_list)
    p = common(sub.add_parser("simulate", help="one run, resumable"))
    p.add_argument("--run", required=True)
    p.add_argument("--threads-per-run", type=int, default=1)
    p.add_argument("--deadline", type=float, default=None,
                   help="wall-clock time (epoch s) at which the run stops at its next frame, checkpoint stored")
    p.add_argument("--max-wall-seconds", type=float, default=None,
                   help="stop like at the deadline after this much wall time (a scheduler's time limit)")
    p.add_argument("--job-minutes", type=float, default=None,
                   help="the job's time limit (the rule's runtime); applied inside a Slurm job (SLURM_JOB_ID)")
    p.add_argument("--margin", type=float, default=0.0,
                   help="seconds before the deadline to ask for the stop (a frame interval may still run)")
    p.set_defaults(func=cmd_simulate)
    p = common(sub.add_parser("analyze", help="dilatant-analyze over a group's recorded frames"))
    p.add_argument("--group", required=True, choices=sorted(analysis.GROUPS) + ["shear_first_half",
                                                                                "shear_second_half"])
    p.add_argument("--bootstrap", type=int, default=1000)
    p.add_argument("--threads", type=int, default=2)
    p.set_defaults(func=cmd_analyze)
    p = common(sub.add_parser("block-fits", help="fits with block-bootstrap errors from the stored profiles"))
    p.add_argument("--group", required=True, choices=sorted(analysis.GROUPS))
    p.add_argument("--bootstrap", type=int, default=500)
    p.add_argument("--out", required=True, help="JSON file")
    p.set_defaults(func=cmd_block_fits)
    p = common(sub.add_parser("status", help="each run's state (a Markdown table)"))
    p.add_argument("--doc", default=None,
                   help="write the state and the finished runs' tables between this Markdown file's "
                        "campaign-status markers instead (docs/reproduction.md)")
    p.set_defaults(func=cmd_status)
    p = common(sub.add_parser("reopen", help="a run that finished drifting records on"))
    p.add_argument("--run", required=True)
    p.set_defaults(func=cmd_reopen)
    p = common(sub.add_parser("interim", help="the figures from the finished runs' stored profiles, "
                                              "while the campaign runs"))
    p.add_argument("--figdir", required=True, help="where the PNGs go (docs/reproduction/study)")
    p.set_defaults(func=cmd_interim)
    p = common(sub.add_parser("report", help="constants, figures and report.md"))
    p.add_argument("--docdir", required=True, help="where constants.json, the figures and reproduction.md go")
    p.set_defaults(func=cmd_report)
    return ap


def main():
    a = parser().parse_args()
    a.work = os.path.abspath(a.work or os.path.join(HERE, "out", a.profile))
    a.results = os.path.abspath(a.results or os.path.join(HERE, "results", a.profile))
    return a.func(a)


if __name__ == "__main__":
    sys.exit(main())
