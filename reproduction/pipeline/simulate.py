"""One simulation of the campaign: spin-up until steady, then the recording, resumable
from its checkpoint and stoppable at a wall-clock deadline.

State lives in the results directory (store.py), the executable's outputs in the work
directory; a fresh clone continues from the stored checkpoint."""

import math
import os
import shutil
import signal
import subprocess
import time
import tomllib


from . import runs, steady, store

EXIT_UNFINISHED = 75  # stopped at the deadline with a checkpoint stored (EX_TEMPFAIL)


class RunFailed(Exception):
    pass


def frame_times(t_before, t_now, frame_every):
    """The times of the frames an invocation wrote between t_before and t_now (exclusive,
    inclusive): the multiples of frame_every, where the runner writes them. Either end
    may lie between two frames (a stop at the deadline ends a run at its next series
    row); the last of them is the frame file's last frame."""
    first = math.floor(t_before / frame_every + 1e-6) + 1
    last = math.floor(t_now / frame_every + 1e-6)
    return [round(m * frame_every, 9) for m in range(first, last + 1)]


def slide_recording(st, ph, ok, failing, t_now):
    """A recording that has reached its length (st["t_steady"] + ph.record) but drifts
    over it (ok False, `failing` its columns): its start moves on by ph.slide, the frames
    before the new start count as spin-up, and the run records on; not beyond ph.slide_max
    in all. Returns True when it moved."""
    slid = st.get("slid", 0.0)
    if ok or ph.slide is None or slid + ph.slide > ph.slide_max + 1e-9:
        return False
    st["t_steady"] = round(st["t_steady"] + ph.slide, 9)
    st["slid"] = round(slid + ph.slide, 9)
    st["t_recorded"] = round(t_now - st["t_steady"], 9)
    st.setdefault("slides", []).append(dict(t=round(t_now, 9), failing=failing))
    return True


class Deadline:
    """Wall-clock limit of this invocation (epoch seconds; None: none). `margin`: the
    time one frame interval may still need after the stop request (the executables
    stop at their next frame)."""

    def __init__(self, epoch, margin=0.0):
        self.epoch, self.margin = epoch, margin

    def passed(self):
        return STOP_REQUESTED[0] or (self.epoch is not None and time.time() >= self.epoch - self.margin)


# Set by the SIGTERM/SIGINT handler of the command line (campaign.py): a scheduler's
# time limit (Slurm sends SIGTERM) stops the run at its next series row, like the deadline.
STOP_REQUESTED = [False]


def fmt(v):
    return repr(v) if isinstance(v, float) else str(v)


class Run:
    def __init__(self, run, work, results, bindir, threads, deadline, log):
        self.run, self.work, self.results, self.bindir = run, work, results, bindir
        self.ph = run["phases"]
        self.deadline, self.log = deadline, log
        self.stpath = os.path.join(results, "state.json")
        self.logfile = os.path.join(work, "driver.log")
        self.base = [runs.executable(bindir, run["exe"]), "--out", work, "--threads",
                     str(run.get("threads", threads)), "--quiet"]
        self.stopped = False

    # --- the executable -----------------------------------------------------------
    def exe(self, args):
        """One invocation; SIGTERM at the deadline (the runner stops at its next
        series row with a checkpoint, between frames if need be). Returns wall seconds."""
        cmd = self.base + args
        t = time.time()
        with open(self.logfile, "a") as lf:
            lf.write("$ " + " ".join(cmd) + "\n")
            lf.flush()
            # Its own session: a Ctrl-C reaches this driver only, which forwards one
            # SIGTERM (a second one would end the executable at once, without a checkpoint).
            p = subprocess.Popen(cmd, stdout=lf, stderr=subprocess.STDOUT, start_new_session=True)
            while True:
                try:
                    rc = p.wait(timeout=0.5)
                    break
                except subprocess.TimeoutExpired:
                    # Not in the first 2 s: the executable installs its handler once started.
                    if self.deadline.passed() and not self.stopped and time.time() - t > 2.0:
                        self.stopped = True
                        self.log("%s: deadline, stopping (checkpoint at the current step)" % self.run["name"])
                        p.send_signal(signal.SIGTERM)
        # A scheduler's SIGTERM may reach the executable and this driver at once.
        self.stopped = self.stopped or STOP_REQUESTED[0]
        # Stopped: 130/143 from the runner's own handler (checkpointed where it stopped), -15
        # when the signal came before the runner installed it (no checkpoint yet).
        if rc != 0 and not (self.stopped and rc in (130, 143, -signal.SIGTERM)):
            raise RunFailed("%s exited with %d (see %s)" % (cmd[0], rc, self.logfile))
        return time.time() - t

    def sets(self):
        out = []
        for k, v in self.run["sets"].items():
            out += ["--set", "%s=%s" % (k, fmt(v))]
        return out

    def config(self):
        with open(os.path.join(self.work, "config.toml"), "rb") as f:
            return tomllib.load(f)

    def timestep(self):
        return self.config()["numerics"]["timestep"]

    def checkpoint_time(self):
        with open(os.path.join(self.work, "checkpoint.latest")) as f:
            return int(f.read().split()[0]) * self.timestep()

    def series(self):
        return steady.read_series(os.path.join(self.work, "series.csv"))

    # --- state ---------------------------------------------------------------------
    def load_state(self):
        st = store.load_json(self.stpath)
        return self.fresh_state() if st is None else st

    def fresh_state(self):
        st = dict(name=self.run["name"], phase="spinup", t=0.0, checks=[], wall_spinup=0.0, wall_record=0.0,
                  sets=self.run["sets"], phases=self.ph.as_dict(), exe=self.run["exe"], kind=self.run["kind"],
                  group=self.run["group"], t_recorded=0.0)
        st.update({k: self.run[k] for k in ("target_I", "Pw", "Vw") if k in self.run})
        return st

    def save(self, st, finished=False):
        """The checkpoint (while unfinished), series and config, then the state into the
        results: killed in between, the state is at most one step behind the checkpoint,
        and a continuation only runs fewer steps in its next chunk."""
        if finished:
            store.drop_checkpoint(self.results)
        elif os.path.exists(os.path.join(self.work, "checkpoint.latest")):
            store.save_checkpoint(self.work, self.results)
        for name, dst in (("series.csv", "series.csv.gz"), ("config.toml", "config.toml")):
            src = os.path.join(self.work, name)
            if os.path.exists(src):
                (store.gzip_copy if dst.endswith(".gz") else shutil.copyfile)(src, os.path.join(self.results, dst))
        store.save_json(self.stpath, st)

    # --- phases --------------------------------------------------------------------
    def spinup(self, st):
        ph = self.ph
        while st["phase"] == "spinup" and not self.stopped and not self.deadline.passed():
            # The next chunk's end on the grid of chunks: a stop may have left the run
            # between two (the runner checkpoints where it stopped).
            t_next = round((math.floor(st["t"] / ph.chunk + 1e-6) + 1) * ph.chunk, 9)
            resume = os.path.exists(os.path.join(self.work, "checkpoint.latest"))
            args = ["--resume"] if resume else ["--overwrite"] + self.sets()
            args += ["--duration", fmt(t_next), "--frame-every", fmt(ph.chunk), "--set", "run.checkpoint_every=1"]
            st["wall_spinup"] += self.exe(args)
            if not os.path.exists(os.path.join(self.work, "checkpoint.latest")):
                return  # stopped before its first checkpoint: the next invocation starts over
            st["t"] = round(self.checkpoint_time(), 9)
            if st["t"] < t_next - 1e-9:
                break  # stopped early at the deadline
            ok, det = steady.stationarity(self.series(), self.run["checks"], ph.window)
            for c in st["checks"]:
                c.pop("details", None)  # only the latest check keeps its drifts: state.json stays small
            st["checks"].append(dict(t=t_next, ok=ok, failing=steady.failing(det),
                                     # the bulk columns, and the slab columns that fail
                                     details={c: d for c, d in det.items() if "_slab_" not in c or not d["ok"]}))
            twice = len(st["checks"]) >= 2 and st["checks"][-2]["ok"]
            if (ok and twice and t_next >= ph.spin_min - 1e-9) or t_next >= ph.spin_max - 1e-9:
                st.update(phase="record", t_steady=t_next, converged=bool(ok))
                self.log("%s: %s after %.3f s simulated (%.0f s wall)%s" % (
                    self.run["name"], "stationary" if ok else "NOT stationary, spin-up limit reached", t_next,
                    st["wall_spinup"], "" if ok else ": " + ", ".join(steady.failing(det))))
            self.save(st)

    def record(self, st):
        ph = self.ph
        chunk = ph.record_chunk or ph.record
        while st["phase"] == "record" and not self.stopped and not self.deadline.passed():
            t_end = round(st["t_steady"] + ph.record, 9)
            t_before = round(st["t_steady"] + st["t_recorded"], 9)
            t_now = t_before
            if t_before < t_end - 1e-9:  # else reopened at its end (campaign.py reopen): judge it first
                t_target = round(min(t_end, t_before + chunk), 9)
                st["wall_record"] += self.exe(["--resume", "--duration", fmt(t_target), "--frame-every",
                                               fmt(ph.frame_every), "--set", "run.checkpoint_every=10"])
                t_now = round(self.checkpoint_time(), 9)
                self.store_frame_profiles(t_before, t_now)
                st["t_recorded"] = round(t_now - st["t_steady"], 9)
            if t_now >= t_end - 1e-9:
                ok, det = steady.stationarity(self.series(), self.run["checks"], ph.record, t_now)
                if slide_recording(st, ph, ok, steady.failing(det), t_now):
                    self.log("%s: drifts over the recording (%s): its start moves on to %.2f s" % (
                        st["name"], ", ".join(steady.failing(det)), st["t_steady"]))
                    self.save(st)
                else:
                    self.finish(st, t_now)
            elif self.enough(st, t_now):
                self.finish(st, t_now)
            else:
                self.save(st)

    def enough(self, st, t_now):
        """No-gravity shear cells of the study: stationary over what was recorded and the
        block-bootstrap error of the mean phi below the target (runs.Phases)."""
        ph = self.ph
        if ph.record_min is None or st["t_recorded"] < ph.record_min - 1e-9:
            return False
        s = self.series()
        ok, _ = steady.stationarity(s, self.run["checks"], st["t_recorded"], t_now)
        se, tau = self.mean_phi_error(s, st["t_steady"])
        st["mean_phi_se"], st["mean_phi_autocorr_time"] = se, tau
        return ok and se < ph.phi_se_target

    @staticmethod
    def mean_phi_error(s, t_steady):
        if "mean_phi" not in s:
            return float("inf"), float("nan")
        rec = s["time"] > t_steady + 1e-12
        x, dt = s["mean_phi"][rec], float(s["time"][1] - s["time"][0])
        tau = steady.autocorr_time(x, dt)
        return steady.block_bootstrap_se(x, steady.block_length(tau, dt)), tau

    def finish(self, st, t_end):
        s = self.series()
        ok, det = steady.stationarity(s, self.run["checks"], t_end - st["t_steady"], t_end)
        rec = s["time"] > st["t_steady"] + 1e-12
        dt = float(s["time"][1] - s["time"][0])
        cols = {c[0] for c in self.run["checks"] if not c[0].endswith("_")} | {"mean_phi"}
        acf = {c: steady.autocorr_time(s[c][rec], dt) for c in sorted(cols) if c in s}
        se, _ = self.mean_phi_error(s, st["t_steady"])
        cfg = self.config()
        n = cfg["particles"]["count"]
        steps = int(round(t_end / self.timestep()))
        wall = st["wall_spinup"] + st["wall_record"]
        kept = {c: d for c, d in det.items() if "_slab_" not in c or not d["ok"]}
        if not ok and self.ph.slide is not None:
            # Drifting still after its slides: its last checkpoint stays stored, so that
            # the run can be continued (campaign.py reopen) instead of spun up again.
            store.save_checkpoint(self.work, self.results, store.FINAL_CHECKPOINT)
        st.update(phase="done", t_end=t_end, record_check=dict(ok=ok, failing=steady.failing(det), details=kept),
                  autocorr_time=acf, mean_phi_se=se, frames_recorded=self.ph.frames(t_end - st["t_steady"]),
                  particles=n, steps=steps, wall_total=wall,
                  particle_steps_per_s=n * steps / wall if wall > 0 else None)
        self.save(st, finished=True)
        store.save_json(os.path.join(self.results, "done.json"),
                        dict(name=st["name"], t_end=t_end, frames_recorded=st["frames_recorded"]))
        self.log("%s: recorded %.3f s (%d frames), %.0f s wall in all%s" % (
            st["name"], t_end - st["t_steady"], st["frames_recorded"], wall,
            "" if ok else " (drift within the recording: " + ", ".join(steady.failing(det)) + ")"))

    # --- per-frame profiles --------------------------------------------------------
    def store_frame_profiles(self, t_before, t_now):
        """Coarse-grains each frame recorded in (t_before, t_now] on its own and appends
        its profiles to the results (the frames themselves are not kept)."""
        times = frame_times(t_before, t_now, self.ph.frame_every)
        have = store.recorded_frame_times(os.path.join(self.results, "frame_profiles.csv.gz"))
        out, tmp = [], os.path.join(self.work, "frame_analysis")
        layout = ["--layout", "hopper"] if self.run["kind"] == "hopper" else []
        for k, t in zip(range(len(times), 0, -1), times):  # the frame k from the end of the file
            if t in have:
                continue
            window = "-%d:%s" % (k, "" if k == 1 else "-%d" % (k - 1))
            cmd = [runs.executable(self.bindir, "dilatant-analyze"), os.path.join(self.work, "frames.h5"), "--labels",
                   self.run["name"], "--window", window, "--out", tmp, "--overwrite", "--bootstrap", "2",
                   "--threads", "1"] + layout
            with open(self.logfile, "a") as lf:
                if subprocess.call(cmd, stdout=lf, stderr=subprocess.STDOUT) != 0:
                    raise RunFailed("dilatant-analyze of frame %.3f s failed (see %s)" % (t, self.logfile))
            with open(os.path.join(tmp, "profiles.csv")) as f:
                header = f.readline().strip().split(",")
                # Not kept: the frame file's path (machine-specific), the frame count and
                # the standard errors (one frame: empty), the classification (refitted later).
                keep = [k for k, h in enumerate(header)
                        if h not in ("source", "frames", "below_mu_s") and not h.endswith("_se")]
                rows = [",".join(r[k] for k in keep) for r in (l.strip().split(",") for l in f if l.strip())]
                out.append((t, ",".join(header[k] for k in keep), rows))
        store.append_frame_profiles(self.results, out)


def simulate(run, work, results, bindir, threads=1, deadline=None, margin=0.0, log=print):
    """Runs (or continues) one run. Returns 0 when finished, EXIT_UNFINISHED when the
    deadline stopped it (its checkpoint stored in `results`)."""
    os.makedirs(work, exist_ok=True)
    os.makedirs(results, exist_ok=True)
    if store.restore_checkpoint(work, results):
        log("%s: continuing from the stored checkpoint" % run["name"])
    r = Run(run, work, results, bindir, threads, Deadline(deadline, margin), log)
    st = r.load_state()
    if st["phase"] != "done" and not os.path.exists(os.path.join(work, "checkpoint.latest")):
        st = r.fresh_state()  # nothing to continue from: start over
    if st["phase"] == "done":
        store.save_json(os.path.join(results, "done.json"), dict(name=st["name"], t_end=st["t_end"],
                                                                 frames_recorded=st["frames_recorded"]))
        return 0
    r.spinup(st)
    r.record(st)
    return 0 if st["phase"] == "done" else EXIT_UNFINISHED
