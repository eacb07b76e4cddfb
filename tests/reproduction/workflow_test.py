#!/usr/bin/python3
"""Unit tests of the campaign's Python parts (ctest reproduction_workflow_unit): the
steady-state test, the block bootstrap, the phi(I) and mu(I) fits of the stored
profiles, the stored checkpoint. Seconds; numpy only."""

import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

REPRO = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "reproduction")
sys.path.insert(0, REPRO)
from pipeline import analysis, conventions, nonlocal_branch, profile_fits, runs, simulate, status_doc, steady, store  # noqa: E402


def ar1(n, rho, seed):
    rng = np.random.default_rng(seed)
    e = rng.normal(size=n)
    x = np.empty(n)
    x[0] = e[0] / math.sqrt(1 - rho * rho)
    for k in range(1, n):
        x[k] = rho * x[k - 1] + e[k]
    return x


class FrameTimes(unittest.TestCase):
    def test_an_invocation_between_frames(self):
        # The chute of 2026-12-22: recording from 12.0 s, stopped at the deadline at
        # 20.76 s (a series row between frames): 87 frames, 12.1 to 20.7 s. Counting
        # (t_now - t_before) / frame_every gave 88 and asked for a frame before the file's first.
        t = simulate.frame_times(12.0, 20.76, 0.1)
        self.assertEqual(len(t), 87)
        self.assertEqual((t[0], t[-1]), (12.1, 20.7))
        # ... and the continuation from there to the end of the recording: 20.8 to 25.9 s.
        t = simulate.frame_times(20.76, 25.9, 0.1)
        self.assertEqual((len(t), t[0], t[-1]), (52, 20.8, 25.9))

    def test_on_the_grid(self):
        self.assertEqual(simulate.frame_times(3.2, 4.2, 0.1), [round(3.3 + 0.1 * k, 9) for k in range(10)])
        self.assertEqual(simulate.frame_times(4.27, 4.27, 0.1), [])
        self.assertEqual(simulate.frame_times(4.2, 4.27, 0.1), [])


class SlidingRecording(unittest.TestCase):
    PH = runs.Phases(chunk=0.1, window=2.0, spin_min=2.0, spin_max=20.0, record=20.0, frame_every=0.1, slide=2.0,
                     slide_max=6.0)

    def test_a_drifting_recording_moves_on_until_its_allowance_is_spent(self):
        # The chute of 2026-12-22: steady from 5.9 s by the 2 s spin-up window, its 20 s
        # recording drifting.
        st = dict(name="chute", t_steady=5.9, t_recorded=20.0)
        self.assertTrue(simulate.slide_recording(st, self.PH, False, ["phi_slab_3"], 25.9))
        self.assertEqual((st["t_steady"], st["t_recorded"], st["slid"]), (7.9, 18.0, 2.0))
        self.assertEqual(st["slides"], [dict(t=25.9, failing=["phi_slab_3"])])
        # Two more slides, each after 2 s more of recording; then the allowance is spent.
        self.assertTrue(simulate.slide_recording(st, self.PH, False, [], 27.9))
        self.assertTrue(simulate.slide_recording(st, self.PH, False, [], 29.9))
        self.assertEqual((st["t_steady"], st["t_recorded"], st["slid"]), (11.9, 18.0, 6.0))
        self.assertFalse(simulate.slide_recording(st, self.PH, False, [], 31.9))
        self.assertEqual(st["t_steady"], 11.9)

    def test_a_stationary_recording_or_a_profile_without_slides_stays(self):
        st = dict(name="x", t_steady=5.9, t_recorded=20.0)
        self.assertFalse(simulate.slide_recording(st, self.PH, True, [], 25.9))
        self.assertFalse(simulate.slide_recording(st, runs.SHORT_CELL, False, ["height"], 25.9))
        self.assertEqual((st["t_steady"], "slid" in st), (5.9, False))

    def test_stored_profiles_before_the_recording_start_are_left_out(self):
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "run"))
            header = "series,position,x,y,z," + ",".join(profile_fits.FIELDS)
            fields = len(profile_fits.FIELDS)
            rows = [(t, [",".join(["run", str(p), "0", "0", "0"] + ["%g" % (t + p)] * fields) for p in range(3)])
                    for t in (1.0, 1.1, 1.2, 1.3)]
            store.append_frame_profiles(os.path.join(d, "run"), [(t, header, r) for t, r in rows])
            store.save_json(os.path.join(d, "run", "state.json"), dict(t_steady=1.1))
            t, a = profile_fits.load_run(d, "run")
            self.assertEqual(list(t), [1.2, 1.3])
            self.assertEqual(a.shape, (2, 3, len(profile_fits.FIELDS)))
            self.assertAlmostEqual(a[0, 2, 0], 3.2)


class Conventions(unittest.TestCase):
    def test_each_diameter_convention_rescales_A_as_it_rescales_I(self):
        # Two synthetic shear cells on phi = 0.59 - 0.13 I with the local mean d 1.1 d_m:
        # the default fit gives A = 0.13; with d_m in I (I / 1.1) A = 0.143; with the size
        # distribution's E[d^4]/E[d^3] = 1.0388 d_m, A = 0.13 x 1.1 / 1.0388.
        F = profile_fits.FIELDS
        dm, rho = 8e-4, 2500.0
        with tempfile.TemporaryDirectory() as d:
            for run, gdots in (("a", (2.0, 5.0, 10.0)), ("b", (20.0, 40.0, 80.0))):
                os.makedirs(os.path.join(d, run))
                with open(os.path.join(d, run, "config.toml"), "w") as f:
                    f.write("[particles]\nmean_diameter = %r\ndiameter_min_ratio = 0.8\ndiameter_max_ratio = 1.2\n"
                            "[material]\ndensity = %r\n" % (dm, rho))
                store.save_json(os.path.join(d, run, "state.json"), dict(t_steady=0.0))
                rows = []
                for p, g in enumerate(gdots):
                    P = 100.0
                    I = g * 1.1 * dm * math.sqrt(rho / P)
                    v = dict.fromkeys(F, 0.0)
                    v.update(phi=0.59 - 0.13 * I, d=1.1 * dm, sigma_xx=P, sigma_yy=P, sigma_zz=P, sigma_xz=0.4 * P,
                             dvx_dz=g)
                    rows.append(",".join([run, str(p), "0", "0", "0"] + ["%.17g" % v[k] for k in F]))
                header = "series,position,x,y,z," + ",".join(F)
                store.append_frame_profiles(os.path.join(d, run), [(t, header, rows) for t in (0.1, 0.2)])
            got = {(r["averaging"], r["diameter"], r["fit_range"]): r for r in conventions.table_rows(["a", "b"], d)}
        fields, per_frame = conventions.AVERAGING[0][1], conventions.AVERAGING[1][1]
        local, nominal, dist = (dict(conventions.DIAMETER)[k] for k in ("local", "nominal", "distribution"))
        self.assertAlmostEqual(got[(fields, local, "all")]["A"], 0.13, places=9)
        self.assertAlmostEqual(got[(per_frame, local, "all")]["A"], 0.13, places=9)
        self.assertAlmostEqual(got[(fields, nominal, "all")]["A"], 0.143, places=9)
        self.assertAlmostEqual(got[(fields, dist, "all")]["A"], 0.143 / conventions.volume_weighted_mean(0.8, 1.2),
                               places=9)
        self.assertAlmostEqual(got[(fields, local, "all")]["phi_c"], 0.59, places=9)
        self.assertEqual(got[(fields, local, "I >= 0.01")]["points"], 5)  # the slowest point has I = 0.0088
        # No frame stored d_volume: no volume-weighted row.
        self.assertFalse(any(k[1] == dict(conventions.DIAMETER)["volume"] for k in got))


def write_cell(d, run, I_and_phi, frames=10, dm=8e-4, rho=2500.0, P=100.0):
    """A run's stored frame profiles: positions at the given (I, phi), layered, the same every frame."""
    F = profile_fits.FIELDS
    os.makedirs(os.path.join(d, run))
    store.save_json(os.path.join(d, run, "state.json"), dict(t_steady=0.0))
    rows = []
    for p, (I, phi) in enumerate(I_and_phi):
        v = dict.fromkeys(F, 0.0)
        v.update(phi=phi, d=dm, sigma_xx=P, sigma_yy=P, sigma_zz=P, sigma_xz=0.4 * P, dvx_dz=I * math.sqrt(P / rho) / dm)
        rows.append(",".join([run, str(p), "0", "0", "0"] + ["%.17g" % v[k] for k in F]))
    header = "series,position,x,y,z," + ",".join(F)
    store.append_frame_profiles(os.path.join(d, run), [(0.1 * (k + 1), header, rows) for k in range(frames)])


def line(I):
    """The synthetic shear cells' phi(I): phi_c 0.59, A 0.13."""
    return 0.59 - 0.13 * I


def write_line_cells(d):
    """Two shear cells on line(I), at I 0.01-0.1 and 0.2-0.6."""
    write_cell(d, "a", [(I, line(I)) for I in (0.01, 0.03, 0.1)])
    write_cell(d, "b", [(I, line(I)) for I in (0.2, 0.4, 0.6)])


class InterimFigures(unittest.TestCase):
    RUNS = [dict(name="a", group="shear"), dict(name="b", group="shear"), dict(name="c", group="shear"),
            dict(name="gravity_hooke", group="gravity"), dict(name="gravity_hooke_linear", group="gravity"),
            dict(name="gravity_hertz", group="gravity"), dict(name="chute", group="chute"),
            dict(name="hopper", group="hopper")]

    def finish(self, d, names):
        for n in names:
            os.makedirs(os.path.join(d, n), exist_ok=True)
            store.save_json(os.path.join(d, n, "done.json"), dict(frames_recorded=10))
            with open(os.path.join(d, n, "config.toml"), "w") as f:
                f.write("[material]\ndensity = 2500.0\n")

    def test_each_group_holds_its_finished_runs_and_a_pair_only_when_both_are(self):
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "c"))  # begun, not finished
            self.finish(d, ["a", "b", "gravity_hooke_linear", "gravity_hertz", "chute"])
            groups = analysis.interim_groups(self.RUNS, d)
            # The Hertz cell is Figure 3's only through its comparison with Hooke (hertz).
            self.assertEqual(groups, {"shear": ["a", "b"], "other": ["gravity_hooke_linear", "chute"]})
            self.finish(d, ["gravity_hooke"])
            groups = analysis.interim_groups(self.RUNS, d)
        self.assertEqual(list(groups)[0], "shear")  # first: the others read its mu_s
        self.assertEqual(groups["hertz"], ["gravity_hooke", "gravity_hertz"])
        self.assertEqual(groups["start"], ["gravity_hooke", "gravity_hooke_linear"])
        self.assertNotIn("hopper", groups)

    def test_the_finished_cells_are_refitted_and_drawn(self):
        with tempfile.TemporaryDirectory() as d:
            write_line_cells(d)
            self.finish(d, ["a", "b"])
            work, figdir = os.path.join(d, "work"), os.path.join(d, "figs")
            groups = analysis.interim(self.RUNS, work, d, figdir, log=lambda m: None)
            fits = store.load_json(os.path.join(work, "interim", "analysis", "shear", "fits.json"))
            drawn = sorted(os.listdir(figdir))
        self.assertEqual(groups, {"shear": ["a", "b"]})
        self.assertAlmostEqual(fits["phi_I"]["phi_c"], 0.59, places=9)  # line(I), exact points
        self.assertAlmostEqual(fits["phi_I"]["A"], 0.13, places=9)
        self.assertIn("fig2_phi_I_shear.png", drawn)
        self.assertNotIn("fig3_phi_I_other.png", drawn)  # no other geometry has finished


class NonlocalBranch(unittest.TestCase):
    def test_the_departure_is_the_highest_I_below_the_local_range_where_phi_is_over_the_line(self):
        with tempfile.TemporaryDirectory() as d:
            write_line_cells(d)
            # Over the line by 0.02 and 0.01 at I = 0.001 and 0.005; by 0.004 (less than
            # ABOVE) at 0.01; by 0.01 again at I = 0.5, near a wall, outside the search.
            over = {0.001: 0.02, 0.005: 0.01, 0.01: 0.004, 0.05: 0.0, 0.1: 0.0, 0.2: 0.0, 0.5: 0.01}
            write_cell(d, "geometry", [(I, line(I) + v) for I, v in over.items()])
            (r,) = nonlocal_branch.branches([("geometry", True)], ["a", "b"], d, 2500.0, replicates=20)
        self.assertAlmostEqual(r["line_phi_c"], 0.59, places=9)
        self.assertAlmostEqual(r["line_A"], 0.13, places=9)
        self.assertAlmostEqual(r["departure_I"], 0.005, places=9)
        self.assertAlmostEqual(r["phi_max"], line(0.001) + 0.02, places=9)
        self.assertAlmostEqual(r["I_at_phi_max"], 0.001, places=9)
        self.assertAlmostEqual(r["max_above_line"], 0.02, places=9)
        # Every frame the same: the resampled frames give the same answer.
        self.assertAlmostEqual(r["departure_I_se"], 0.0, places=12)
        self.assertEqual(r["blocks"], 10)
        self.assertTrue(nonlocal_branch.markdown([r])[2].startswith("| geometry | 10 | 10 x 1 frames | 0.005 (0.005-0.005) |"))

    def test_no_position_over_the_line_gives_no_departure(self):
        b = nonlocal_branch.branch([0.001, 0.01, 0.1], [0.59, 0.588, 0.577], dict(phi_c=0.59, A=0.13))
        self.assertTrue(math.isnan(b["departure_I"]))
        self.assertAlmostEqual(b["phi_max"], 0.59)


class StatusDoc(unittest.TestCase):
    def test_the_block_between_the_markers_is_the_stored_results_state(self):
        with tempfile.TemporaryDirectory() as d:
            write_line_cells(d)
            write_cell(d, "geo", [(0.001, line(0.001) + 0.03), (0.05, line(0.05)), (0.2, line(0.2))])
            for run in ("a", "b", "geo"):
                with open(os.path.join(d, run, "config.toml"), "w") as f:
                    f.write("[particles]\nmean_diameter = 8e-4\ndiameter_min_ratio = 0.8\ndiameter_max_ratio = 1.2\n"
                            "[material]\ndensity = 2500.0\n")
                store.save_json(os.path.join(d, run, "state.json"),
                                dict(phase="done", t=1.0, t_steady=0.0, t_recorded=1.0, t_end=1.0, converged=True))
            runs_ = [dict(name="a", group="shear"), dict(name="b", group="shear"), dict(name="geo", group="other"),
                     dict(name="later", group="shear")]
            doc = os.path.join(d, "page.txt")  # a Markdown page
            with open(doc, "w") as f:
                f.write("# Title\nbefore\n%s\nold state\n%s\nafter\n" % (status_doc.BEGIN, status_doc.END))
            status_doc.write(doc, runs_, d)
            with open(doc) as f:
                text = f.read()
        self.assertTrue(text.startswith("# Title\nbefore\n" + status_doc.BEGIN + "\n"))
        self.assertTrue(text.endswith(status_doc.END + "\nafter\n"))
        self.assertNotIn("old state", text)
        self.assertIn("3 of 4 runs finished, 0 recording, 0 in spin-up, 1 not started", text)
        self.assertIn("| later | not started |", text)
        self.assertIn("| a | finished | 1.00 | 0.00 | yes | 1.00 |", text)
        self.assertIn("| geo | 10 | 10 x 1 frames | 0.001 (0.001-0.001) |", text)  # the branch table
        self.assertIn("| 2 | 6 | 0.5900 | 0.1300 |", text)  # the default convention's fit: 2 runs, 6 points
        # Its block-bootstrap line: frames all alike, so every replicate refits the same points.
        self.assertIn("Block-bootstrap errors of the default convention's fit", text)
        self.assertIn("A 0.1300", text)
        with self.assertRaises(ValueError):
            status_doc.replace("no markers here", "x")


class StoredFrameProfiles(unittest.TestCase):
    def test_rows_of_another_column_set_join_the_file_in_its_columns(self):
        # A run begun by a build without d_volume and continued by one that writes it
        # (or the other way round): one header, every row in its columns.
        with tempfile.TemporaryDirectory() as d:
            store.append_frame_profiles(d, [(0.1, "series,position,phi,d", ["a,0,0.5,0.001", "a,1,0.6,0.002"])])
            store.append_frame_profiles(d, [(0.2, "series,position,phi,d,d_volume", ["a,0,0.51,0.0011,0.0012"])])
            store.append_frame_profiles(d, [(0.3, "series,position,d,phi", ["a,0,0.0013,0.52"])])
            header, rows = store.read_frame_profiles(os.path.join(d, "frame_profiles.csv.gz"))
            self.assertEqual(header, ["frame_time", "series", "position", "phi", "d"])
            self.assertEqual(rows, [["0.1", "a", "0", "0.5", "0.001"], ["0.1", "a", "1", "0.6", "0.002"],
                                    ["0.2", "a", "0", "0.51", "0.0011"], ["0.3", "a", "0", "0.52", "0.0013"]])


class Reopen(unittest.TestCase):
    def test_a_run_that_finished_drifting_records_on_from_its_final_checkpoint(self):
        campaign = os.path.join(REPRO, "campaign.py")
        with tempfile.TemporaryDirectory() as d:
            res = os.path.join(d, "chute")
            os.makedirs(res)
            st = dict(name="chute", phase="done", t_steady=5.9, t_recorded=20.0, t_end=25.9, slid=0.0,
                      record_check=dict(ok=False, failing=["phi_slab_3"]), frames_recorded=200)
            store.save_json(os.path.join(res, "state.json"), st)
            store.save_json(os.path.join(res, "done.json"), dict(name="chute"))
            reopen = [sys.executable, campaign, "reopen", "--profile", "study", "--bindir", d, "--results", d,
                      "--run", "chute"]
            # Without its final checkpoint there is nothing to continue from.
            self.assertNotEqual(subprocess.run(reopen, capture_output=True).returncode, 0)
            with open(os.path.join(res, store.FINAL_CHECKPOINT), "wb") as f:
                f.write(b"checkpoint")
            self.assertEqual(subprocess.run(reopen, capture_output=True).returncode, 0)
            st = store.load_json(os.path.join(res, "state.json"))
            self.assertEqual((st["phase"], st["t_steady"], st["t_recorded"], st["slid"]), ("record", 5.9, 20.0, 0.0))
            self.assertNotIn("t_end", st)
            self.assertEqual(sorted(os.listdir(res)), [store.CHECKPOINT, "state.json"])
            # A stationary finished run is not reopened.
            st.update(phase="done", record_check=dict(ok=True))
            store.save_json(os.path.join(res, "state.json"), st)
            self.assertNotEqual(subprocess.run(reopen, capture_output=True).returncode, 0)


class BlockBootstrap(unittest.TestCase):
    def test_error_of_a_correlated_mean(self):
        # AR(1), rho = 0.9: integrated correlation time 0.5 + rho/(1-rho) = 9.5 samples,
        # Var(mean) = var * 2 tau / n. Blocks of 10 tau (~95 samples, ~200 blocks)
        # underestimate the variance by ~10 % (5 % in the error) and the estimate of one
        # series scatters by ~7 % (seeds 1-11: 0.84-0.99 of the truth): 25 % allows both.
        # The naive error, sqrt(2 tau) = 4.4 x smaller, fails it.
        rho, n = 0.9, 20000
        x = ar1(n, rho, 7)
        tau = steady.autocorr_time(x, 1.0)
        self.assertAlmostEqual(tau, 9.5, delta=2.5)
        truth = math.sqrt(1 / (1 - rho * rho) * 2 * 9.5 / n)
        se = steady.block_bootstrap_se(x, steady.block_length(tau, 1.0), replicates=400)
        self.assertLess(abs(se / truth - 1), 0.25, (se, truth))
        self.assertLess(x.std() / math.sqrt(n), 0.5 * truth)

    def test_too_few_blocks_give_no_error(self):
        self.assertEqual(steady.block_bootstrap_se(np.arange(20.0), 5), float("inf"))


class Stationarity(unittest.TestCase):
    def series(self, drift):
        t = np.arange(0, 0.2, 1e-3)
        rng = np.random.default_rng(3)
        s = {"time": t}
        for k in range(3):
            s["phi_slab_%d" % k] = 0.6 + 0.002 * rng.normal(size=len(t)) + drift * t / 0.2 * (k == 1)
            s["vx_slab_%d" % k] = 0.1 * (k + 1) + 0.001 * rng.normal(size=len(t))
        return s

    def test_profiles_pass_when_steady_and_fail_with_a_drifting_slab(self):
        checks = runs.CELL_PROFILE_CHECKS
        ok, det = steady.stationarity(self.series(0.0), checks, 0.1)
        self.assertTrue(ok, steady.failing(det))
        self.assertEqual(len(det), 6)  # every slab of both profiles tested
        # One slab densifying by 0.02 over the window (4 x the tolerance, 10 x the noise).
        ok, det = steady.stationarity(self.series(0.04), checks, 0.1)
        self.assertFalse(ok)
        self.assertEqual(steady.failing(det), ["phi_slab_1"])

    def test_velocity_tolerance_scales_with_the_fastest_slab(self):
        det = steady.stationarity(self.series(0.0), runs.CELL_PROFILE_CHECKS, 0.1)[1]
        self.assertAlmostEqual(det["vx_slab_0"]["limit"], 0.05 * 0.3, delta=1e-3)


class Fits(unittest.TestCase):
    def test_fits_recover_the_constants(self):
        I = np.logspace(-3, 0, 40)
        phi = 0.59 - 0.13 * I
        mu = 0.38 + (0.64 - 0.38) / (1 + 0.3 / I)
        self.assertAlmostEqual(profile_fits.fit_phi(I, phi)["A"], 0.13, places=9)
        f = profile_fits.fit_mu(I, mu)
        # I_0 from a log grid refined twice: relative steps of ~1e-4.
        self.assertAlmostEqual(f["I_0"], 0.3, delta=3e-4)
        self.assertAlmostEqual(f["mu_s"], 0.38, delta=1e-4)

    def test_derived_fields_of_simple_shear(self):
        m = np.zeros((1, len(profile_fits.FIELDS)))
        f = {k: i for i, k in enumerate(profile_fits.FIELDS)}
        m[0, f["phi"]], m[0, f["d"]] = 0.6, 1e-3
        m[0, [f["sigma_xx"], f["sigma_yy"], f["sigma_zz"]]] = 100.0
        m[0, f["sigma_xz"]], m[0, f["dvx_dz"]] = 40.0, 10.0
        phi, I, mu = profile_fits.derive(m, 2500.0, layered=True)
        self.assertAlmostEqual(mu[0], 0.4)
        self.assertAlmostEqual(I[0], 10.0 * 1e-3 / math.sqrt(100.0 / 2500.0))


class StoredCheckpoint(unittest.TestCase):
    def test_round_trip(self):
        with tempfile.TemporaryDirectory() as d:
            work, res, fresh = (os.path.join(d, x) for x in ("work", "res", "fresh"))
            for p in (work, res):
                os.makedirs(p)
            files = {"checkpoint.latest": b"2000\n", "checkpoint-2000.engine": os.urandom(5000),
                     "checkpoint-2000.state": b"x = 1\n", "series.csv": b"time,step\n0,0\n", "config.toml": b"a=1\n"}
            for n, b in files.items():
                with open(os.path.join(work, n), "wb") as f:
                    f.write(b)
            with open(os.path.join(work, "frames.h5"), "wb") as f:
                f.write(b"never stored")
            self.assertEqual(store.save_checkpoint(work, res), 2000)
            self.assertTrue(store.restore_checkpoint(fresh, res))
            self.assertEqual(sorted(os.listdir(fresh)), sorted(files))
            for n, b in files.items():
                with open(os.path.join(fresh, n), "rb") as f:
                    self.assertEqual(f.read(), b)
            self.assertFalse(store.restore_checkpoint(fresh, res))  # a checkpoint is there already


if __name__ == "__main__":
    unittest.main()
