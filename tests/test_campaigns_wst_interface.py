"""The run matrices of the Chapter 4 campaigns (dem.campaigns.wst_cohesive, dem.campaigns.wst_interface) from a
small config: which runs exist, how many, and the arguments each gets. No Snakemake, no DEM."""
import copy
import shlex

import pytest

from dem.campaigns import wst_cohesive as C
from dem.campaigns import wst_interface as I
from dem.campaigns.args import cli_args, number_tag, packing_path
from dem.cli import build_parser
from dem.commands import explicit_only
from dem.commands.wst_cohesive import EXPLICIT_ONLY, SOLVER_KEYS
from dem.errors import ConfigError

CAL, FIT = "results/elastic/calibration.json", "results/elastic/fit.json"
CONFIG = {
    "engine": {"beta_visc": 0.003, "alpha": 0.7},
    "packings": {k: {} for k in ("r1", "r2", "block", "itf")},
    "calibration": {"source": "fit"},
    "cohesive_law": {"energy_width": "diameter", "mu": 0.5, "plate_mu": 0.0},
    "interface_model": {"wedge_angle_deg": 14.0},
    "wst_cohesive": {
        "material": {"e_cmod": 1e10, "k_ratio": 4.5, "sigma": 5e4, "g_c": 0.3},
        "geometry": {"crack_length": 0.02, "plate_contact": "frictional"},
        "servo": {"eta": 0.5, "servo_every": 5},
        "stop_fraction": 0.02, "delta_max": 1e-4, "record_every": 50,
        "rate_check": {"packing": "r2", "seed": 1, "v_h": [0.01, 0.001, 0.0005]},
        "size_check": {"packings": ["r1", "r2"], "seeds": [1, 2], "v_h": 0.001, "solver": "explicit"},
        "ac_calibration": {"reference_sigma": 4e6, "reference_g_c": 100.0, "dtt_packing": "block",
                           "wst_packing": "r1", "seeds": [1, 2], "v_h": 0.001, "delta_max": 8e-4,
                           "dtt_solver": "explicit", "wst_solver": "quasi_static",
                           "solver_check": {"packing": "r2", "seeds": [2], "v_h": 0.001}},
    },
    "wst_interface": {
        "packing": "itf", "seeds": [1], "default_seeds": [1, 2], "solver": "explicit", "v_h": 0.01,
        "ramp_opening": 4e-5,
        "geometry": {"crack_length": 0.056, "interface_rule": "both"},
        "default": {"E": 8e5, "k_ratio": 1.0, "sigma": 1.4e4, "g_c": 5.5, "w_i": 0.002},
        "sweeps": {"E": {"key": "E", "values": [8e5, 8e6]}, "Sigma": {"key": "sigma", "values": [6e3, 1.4e4]},
                   "w": {"key": "w_i", "values": [0.002, 0.004], "E": 1e6}},
        "stop_fraction": 0.02, "stop_opening_factor": 2.0, "window_force_fraction": 0.4, "record_every": 200,
        "im_fit": True, "plate_rotation": "held", "im_load_point": "measured",
        "servo_check": {"v_h": 0.001, "seeds": [1], "profile_bins": 16},
        "band_check": {"seeds": [1], "v_h": 0.002, "delta_max": 0.0015, "profile_bins": 22},
        "dtt": {"crack_length": [0.0, 0.014], "E": 1e6, "sigma": 1.4e4, "g_c": 5.0, "w_i": 0.002, "grip": "mid",
                "pin_height": 0.004, "seeds": [1, 2], "solver": "explicit",
                "rate_check": {"crack_length": 0.014, "seeds": [2], "v_h": 0.00125}},
    },
}


def options(args):
    """{flag: value or True} of a command line."""
    out, words = {}, shlex.split(args)
    for k, w in enumerate(words):
        if w.startswith("--"):
            nxt = words[k + 1] if k + 1 < len(words) else "--"
            out[w] = True if nxt.startswith("--") else nxt
    return out


#: the command's options of the explicit engine, which a quasi-static run must not get (the command refuses them)
EXPLICIT_FLAGS = {"--" + k.replace("_", "-") for k in EXPLICIT_ONLY}


def without_explicit(opts: dict) -> dict:
    return {k: v for k, v in opts.items() if k not in EXPLICIT_FLAGS and k != "--solver"}


def parses_for_the_command(args: str):
    """The run's command line is accepted by wst-cohesive's parser and its solver's option check."""
    ns = build_parser().parse_args(["wst-cohesive", "--packing", "p.h5", *shlex.split(args), "--out", "x.nc"])
    explicit_only(ns, SOLVER_KEYS, EXPLICIT_ONLY, zero_ok=("alpha", "beta_visc", "profile_bins"))


def test_shared_helpers_write_the_workflow_text():
    assert cli_args({"e_cmod": 1e10, "k_ratio": 1.5, "quiet": True, "off": False, "none": None, "name": "a b"}) == \
        "--e-cmod 10000000000.0 --k-ratio 1.5 --quiet --name 'a b'"
    assert (number_tag(1e10), number_tag(2.5), number_tag(0.002 * 1e3)) == ("1e+10", "2.5", "2")
    assert packing_path(CONFIG, "r1", 3) == "results/packings/r1/seed3.h5"
    with pytest.raises(ConfigError, match="no packing named 'r9'"):
        packing_path(CONFIG, "r9", 1)


def test_wst_cohesive_runs_one_per_rate_size_point_and_calibration_seed():
    runs = C.runs(CONFIG, CAL)
    assert sorted(runs) == sorted(
        ["wst_cohesive/rate/v10mm_s", "wst_cohesive/rate/v1mm_s", "wst_cohesive/rate/v0.5mm_s"]
        + [f"wst_cohesive/size/{pk}_seed{s}" for pk in ("r1", "r2") for s in (1, 2)]
        + [f"wst_cohesive/ac/{k}_seed{s}" for k in ("dtt", "wst") for s in (1, 2)]
        + ["wst_cohesive/ac_check/wst_r2_seed2", "wst_cohesive/ac_check/wst_r2_seed2_reference"])
    slow = options(runs["wst_cohesive/rate/v0.5mm_s"]["args"])
    assert (slow["--v-h"], slow["--ac-sigma"], slow["--wedge-angle-deg"], slow["--w-i"]) == ("0.0005", "50000.0", "14.0", "0.0")
    assert runs["wst_cohesive/rate/v0.5mm_s"]["packing"] == "results/packings/r2/seed1.h5"
    assert runs["wst_cohesive/size/r1_seed2"]["packing"] == "results/packings/r1/seed2.h5"
    assert runs["wst_cohesive/size/r1_seed2"]["priority"] == "longest"  # explicit size runs start first
    dtt, wst = (runs[f"wst_cohesive/ac/{k}_seed2"] for k in ("dtt", "wst"))
    assert dtt["packing"] == "results/packings/block/seed2.h5" and wst["packing"] == "results/packings/r1/seed2.h5"
    assert dtt["inputs"] == {"calibration": CAL} and dtt["priority"] == "calibration"
    d, w = options(dtt["args"]), options(wst["args"])
    assert (d["--ac-elastic"], d["--test"], d["--grip"], d["--ac-sigma"]) == (CAL, "dtt", "edges", "4000000.0")
    assert "--wedge-angle-deg" not in d and "--test" not in w and w["--delta-max"] == "0.0008"  # a DTT has no servo
    assert w["--solver"] == "quasi-static" and "--solver" not in d  # dtt_solver explicit: the engine's default
    assert all(r["inputs"] == {} for k, r in runs.items() if "/ac/" not in k and "/ac_check/" not in k)


def test_ac_solver_check_runs_the_calibration_wst_by_its_solver_and_by_the_explicit_engine():
    """ac_calibration.solver_check: on its packing and seeds, the calibration's WST twice, by wst_solver and by
    the explicit engine at the check's v_h; the rest of the command line is the calibration WST's."""
    runs = C.runs(CONFIG, CAL)
    cal = runs["wst_cohesive/ac/wst_seed2"]
    by_solver, ref = (runs[f"wst_cohesive/ac_check/wst_r2_seed2{t}"] for t in ("", "_reference"))
    assert by_solver["packing"] == ref["packing"] == "results/packings/r2/seed2.h5"
    assert by_solver["args"] == cal["args"] and by_solver["solver"] == "quasi_static"
    o = options(ref["args"])
    assert ref["solver"] == "explicit" and o["--solver"] == "explicit" and o["--v-h"] == "0.001"
    assert without_explicit(o) == without_explicit(options(cal["args"]))
    assert not EXPLICIT_FLAGS & set(options(cal["args"])) and {"--v-h", "--eta", "--alpha", "--beta-visc"} <= set(o)
    for run in (by_solver, ref):
        parses_for_the_command(run["args"])
    assert by_solver["inputs"] == ref["inputs"] == {"calibration": CAL}
    assert by_solver["priority"] is None and ref["priority"] is None  # the interface campaign does not wait
    assert C.ac_check_pairs(CONFIG) == (["results/wst_cohesive/ac_check/wst_r2_seed2.nc"],
                                        ["results/wst_cohesive/ac_check/wst_r2_seed2_reference.nc"])
    # an explicit calibration is checked against the explicit engine at another rate, never against itself
    cfg = copy.deepcopy(CONFIG)
    cfg["wst_cohesive"]["ac_calibration"]["wst_solver"] = "explicit"
    cfg["wst_cohesive"]["ac_calibration"]["solver_check"]["v_h"] = 0.0005
    fast, slow = (C.ac_check_runs(cfg, CAL)[f"wst_cohesive/ac_check/wst_r2_seed2{t}"] for t in ("", "_reference"))
    assert (options(fast["args"])["--v-h"], options(slow["args"])["--v-h"]) == ("0.001", "0.0005")
    cfg["wst_cohesive"]["ac_calibration"]["solver_check"]["v_h"] = 0.001
    with pytest.raises(ConfigError, match=r"ac_calibration.solver_check.v_h = 0.001 m/s equals ac_calibration.v_h"):
        C.ac_check_runs(cfg, CAL)


SOLVER_SWITCHES = {  # run matrix, the solver key's block, the key, the runs it selects
    "size_check": (lambda cfg: C.size_runs(cfg), ("wst_cohesive", "size_check"), "solver", "/size/"),
    "ac_dtt": (lambda cfg: C.ac_runs(cfg, CAL), ("wst_cohesive", "ac_calibration"), "dtt_solver", "/ac/dtt"),
    "interface_dtt": (lambda cfg: I.runs(cfg, FIT), ("wst_interface", "dtt"), "solver", "dtt/a"),
}


@pytest.mark.parametrize("switch", sorted(SOLVER_SWITCHES))
def test_solver_switch_keeps_the_explicit_runs_as_they_were(switch):
    """size_check.solver, ac_calibration.dtt_solver, wst_interface.dtt.solver: explicit runs keep their command
    line (no --solver: the engine's default, so their code version and arguments, and the workflow's record
    of them, do not change); quasi_static adds it to the runs the key selects and to no other run, and leaves
    out of them the explicit engine's options (rate, servo, damping, records), which the command refuses."""
    import copy

    matrix, block, key, selected = SOLVER_SWITCHES[switch]
    cfg = copy.deepcopy(CONFIG)
    cfg[block[0]][block[1]][key] = "explicit"
    explicit = matrix(cfg)
    cfg[block[0]][block[1]][key] = "quasi_static"
    qs = matrix(cfg)
    assert sorted(qs) == sorted(explicit)
    chosen = [rid for rid in explicit if selected in rid]
    assert chosen
    for rid in chosen:
        run = explicit[rid]
        assert run["solver"] == "explicit" and "--solver" not in options(run["args"])
        assert qs[rid]["solver"] == "quasi_static" and options(qs[rid]["args"])["--solver"] == "quasi-static"
        q = options(qs[rid]["args"])
        assert without_explicit(q) == without_explicit(options(run["args"])) and not EXPLICIT_FLAGS & set(q)
        assert {"--alpha", "--beta-visc", "--record-every"} <= set(options(run["args"]))
        parses_for_the_command(qs[rid]["args"])
        parses_for_the_command(run["args"])
    assert all(qs[rid] == explicit[rid] for rid in explicit if rid not in chosen)
    assert all("--solver" not in options(r["args"]) for r in C.rate_runs(cfg).values())  # the rates stay explicit


def test_interface_points_are_the_union_of_the_sweeps():
    pts, members = I.points(CONFIG)
    # E and Sigma share the default point; w = 2 mm has its own E (Table 4.4): five points, not six
    assert list(pts) == ["E800000_S14000_G5.5_w2mm", "E8e+06_S14000_G5.5_w2mm", "E800000_S6000_G5.5_w2mm",
                         "E1e+06_S14000_G5.5_w2mm", "E1e+06_S14000_G5.5_w4mm"]
    assert members["Sigma"] == ["E800000_S6000_G5.5_w2mm", "E800000_S14000_G5.5_w2mm"]
    assert I.default_tag(CONFIG) == "E800000_S14000_G5.5_w2mm"
    assert pts["E1e+06_S14000_G5.5_w4mm"] == {"E": 1e6, "k_ratio": 1.0, "sigma": 1.4e4, "g_c": 5.5, "w_i": 0.004}


def test_interface_runs_ids_counts_and_arguments():
    runs = I.runs(CONFIG, FIT)
    kinds = {}
    for rid in runs:
        kinds.setdefault(rid.split("/")[1] if rid.startswith("wst_interface") else "dtt", []).append(rid)
    # default point on 2 seeds, the other 4 points on 1; one servo check, one band check, 2 crack lengths x 2 seeds,
    # one DTT rate check
    assert len(runs) == 2 + 4 + 1 + 1 + 4 + 1
    assert sorted(kinds["dtt"]) == ["dtt/a0mm_seed1", "dtt/a0mm_seed2", "dtt/a14mm_seed1", "dtt/a14mm_seed2"]
    default = runs["wst_interface/E800000_S14000_G5.5_w2mm/seed2"]
    o = options(default["args"])
    assert (o["--ac-contact"], o["--int-E"], o["--int-sigma"], o["--v-h"], o["--fit"]) == \
        (C.AC_CONTACT, "800000.0", "14000.0", "0.01", FIT)
    assert (o["--wedge-angle-deg"], o["--servo-every"], o["--window-force-fraction"]) == ("14.0", "5", "0.4")
    assert default["inputs"] == {"fit": FIT, "ac": C.AC_CONTACT} and default["packing"] == "results/packings/itf/seed2.h5"
    servo = runs["wst_interface/servo_check/seed1"]
    s = options(servo["args"])
    assert (s["--v-h"], s["--profile-bins"], servo["priority"]) == ("0.001", "16", "longest")
    same = ("--v-h", "--profile-bins")
    assert {k: v for k, v in s.items() if k not in same} == {k: v for k, v in o.items() if k not in same}
    band = options(runs["wst_interface/band_check/dtt_seed1"]["args"])
    assert (band["--test"], band["--grip"], band["--crack-length"], band["--delta-max"]) == ("dtt", "edges", "0.0", "0.0015")
    dtt = options(runs["dtt/a14mm_seed2"]["args"])
    assert (dtt["--grip"], dtt["--crack-length"], dtt["--int-E"], dtt["--int-g-c"]) == ("mid", "0.014", "1000000.0", "5.0")
    assert "--wedge-angle-deg" not in dtt and "--wedge-angle-deg" not in band
    # the DTTs' rate check: the campaign's DTT of its crack length and seed, explicit at its own rate
    check = runs["wst_interface/dtt_check/a14mm_seed2"]
    c = options(check["args"])
    assert check["solver"] == "explicit" and "--solver" not in c and c["--v-h"] == "0.00125"
    assert {k: v for k, v in c.items() if k != "--v-h"} == {k: v for k, v in dtt.items() if k != "--v-h"}
    assert check["packing"] == runs["dtt/a14mm_seed2"]["packing"]
    assert I.dtt_check_pairs(CONFIG) == (["results/dtt/a14mm_seed2.nc"],
                                         ["results/wst_interface/dtt_check/a14mm_seed2.nc"])
    for key, value, named in (("crack_length", 0.002, "dtt.crack_length"), ("seeds", [3], "dtt.seeds")):
        bad = copy.deepcopy(CONFIG)
        bad["wst_interface"]["dtt"]["rate_check"][key] = value
        with pytest.raises(ConfigError, match=f"rate_check.{key}.*{named}"):
            I.runs(bad, FIT)
    # the quasi-static sweeps: no rate, no servo, no window; the servo check and the DTTs stay explicit
    qs = copy.deepcopy(CONFIG)
    qs["wst_interface"]["solver"] = "quasi_static"
    q_runs = I.runs(qs, FIT)
    q = options(q_runs["wst_interface/E800000_S14000_G5.5_w2mm/seed2"]["args"])
    assert q["--solver"] == "quasi-static" and q["--int-E"] == "800000.0" and q["--stop-fraction"] == "0.02"
    assert not EXPLICIT_FLAGS & set(q) and {"--v-h", "--servo-every", "--alpha", "--beta-visc"} <= set(o)
    parses_for_the_command(q_runs["wst_interface/E800000_S14000_G5.5_w2mm/seed2"]["args"])
    assert (q["--stop-opening-factor"], q["--window-force-fraction"]) == ("2.0", "0.4")  # the IM's window
    assert q_runs["wst_interface/servo_check/seed1"] == servo and q_runs["dtt/a14mm_seed2"] == runs["dtt/a14mm_seed2"]
    assert {k: v for k, v in q.items() if k != "--solver"} == {k: v for k, v in o.items() if k in q}
    # what the quasi-static solver does not have is a config error at the run matrix, naming both keys
    for key, value, named in (("plate_rotation", "free", "wst_interface.plate_rotation"),
                              ("plate_mu", 0.5, "cohesive_law.plate_mu")):
        bad = copy.deepcopy(qs)
        (bad["cohesive_law"] if key == "plate_mu" else bad["wst_interface"])[key] = value
        with pytest.raises(ConfigError, match=f"{named}.*wst_interface.solver"):
            I.runs(bad, FIT)
    # the thesis's eq 3.12 instead of the fit: no fit file read
    thesis = copy.deepcopy(CONFIG)
    thesis["calibration"]["source"] = "thesis"
    r = I.runs(thesis, FIT)["dtt/a0mm_seed1"]
    assert r["inputs"] == {"ac": C.AC_CONTACT} and options(r["args"])["--thesis-fit"] is True


def test_one_wedge_angle_reaches_the_servo_of_every_wst():
    cfg = copy.deepcopy(CONFIG)
    cfg["interface_model"]["wedge_angle_deg"] = 10.0
    runs = {**C.runs(cfg, CAL), **I.runs(cfg, FIT)}
    wst = [r for r in runs.values() if "--test dtt" not in r["args"]]
    assert len(wst) == 3 + 4 + 2 + 2 + 6 + 1  # rates, sizes, AC WSTs, AC solver check, points, servo
    assert all(options(r["args"])["--wedge-angle-deg"] == "10.0" for r in wst)


def test_what_reads_the_runs():
    means = I.mean_inputs(CONFIG)
    assert means["E800000_S14000_G5.5_w2mm"] == [f"results/wst_interface/E800000_S14000_G5.5_w2mm/seed{s}.nc" for s in (1, 2)]
    assert means["servo_check"] == ["results/wst_interface/servo_check/seed1.nc"]
    assert I.rate_fast_runs(CONFIG) == ["results/wst_interface/E800000_S14000_G5.5_w2mm/seed1.nc"]
    assert I.sweep_means(CONFIG)[0] == "E=results/wst_interface/E800000_S14000_G5.5_w2mm/mean_curve.nc"
    assert len(I.table_points(CONFIG)) == 6 and I.table_points(CONFIG)[-1].endswith("w4mm/im_fit.json")
    # the DTT's interface (w_i = 2 mm, E = 1e6) is the thickness sweep's 2 mm point
    assert I.dtt_reference(CONFIG) == "results/wst_interface/E1e+06_S14000_G5.5_w2mm/im_fit.json"


def test_contradicting_keys_are_refused_by_name():
    cfg = copy.deepcopy(CONFIG)
    cfg["wst_interface"]["im_load_point"] = "pivot"
    with pytest.raises(ConfigError, match="im_load_point = 'pivot' needs wst_interface.plate_rotation = 'free'"):
        I.runs(cfg, FIT)
    cfg = copy.deepcopy(CONFIG)
    cfg["wst_interface"]["band_check"]["seeds"] = [2]
    with pytest.raises(ConfigError, match="band_check.seeds = \\[2\\] must be a subset"):
        I.runs(cfg, FIT)


def test_the_readers_arguments():
    assert C.calibrate_args({"wst_cohesive": {"ac_calibration": {"Sigma_t": 2e6, "G_IC": 120.0}}}) == \
        "--target-sigma 2000000.0 --target-gic 120.0"
    assert C.crack_plane_args(CONFIG) == "--energy-width diameter --crack-length 0.02 --plate-contact frictional --w-i 0.0"
    assert I.crack_plane_args(CONFIG) == "--energy-width diameter --crack-length 0.056 --interface-rule both --w-i 0.002"
    assert I.crack_plane_packings(CONFIG) == ["results/packings/itf/seed1.h5", "results/packings/itf/seed2.h5"]
    cfg = copy.deepcopy(CONFIG)
    cfg["interface_model"].update({"n_springs": 72, "x_f": 0.028})
    assert I.band_im_args(cfg) == "--n-springs 72 --x-f 0.028 --wedge-angle-deg 14.0"


def test_the_thesis_scale_config_has_the_thesis_design():
    """config/config.yaml's Chapter 4 matrix (the dry run of tests/test_workflow.py counts one job per run):
    4 rates, 4 radii x 3 seeds, the AC calibration's DTT and WST and its solver check's two WSTs, 16 interface
    points x 3 specimens, the servo check, the band check's DTT, 3 DTT crack lengths x 3 specimens and the DTTs'
    rate check."""
    from pathlib import Path

    from dem.config import load_config

    cfg = load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
    wc, wi = C.runs(cfg, CAL), I.runs(cfg, FIT)
    kind = {}
    for rid in {**wc, **wi}:
        head = rid.split("/")
        kind.setdefault(head[1] if head[0] in ("wst_cohesive", "wst_interface") else head[0], []).append(rid)
    points = [k for k in kind if k not in ("rate", "size", "ac", "ac_check", "servo_check", "band_check", "dtt",
                                           "dtt_check")]
    assert (len(kind["rate"]), len(kind["size"]), len(kind["ac"]), len(kind["ac_check"])) == (4, 12, 2, 2)
    assert len(points) == 16 and sum(len(kind[p]) for p in points) == 48
    assert (len(kind["servo_check"]), len(kind["band_check"]), len(kind["dtt"]), len(kind["dtt_check"])) == (1, 1, 9, 1)
