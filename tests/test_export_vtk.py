"""ParaView output: the saved states of a tiny cracked plate and a tiny interface WST, written by export-vtk
and read back with meshio, against the run file (counts, positions, forces, broken contacts)."""
import json

import meshio
import numpy as np
import pytest
import xarray as xr

from dem.cli import main
from dem.packing import generate_packing, save_packing

PLATE = ["--half-crack", "0.002", "--e-cmod", "20e9", "--k-ratio", "3.5", "--fn-max", "7.2e3", "--fs-max", "7.2e3",
         "--velocity", "0.05", "--quiet"]
WST = ["--width", "0.04", "--height", "0.044", "--crack-length", "0.014", "--w-i", "0.002", "--groove-width", "0.008",
       "--groove-depth", "0.008", "--support-width", "0.008", "--ac-e-cmod", "2e10", "--ac-k-ratio", "4.5",
       "--ac-sigma", "4e6", "--ac-g-c", "100", "--int-E", "1e6", "--thesis-fit", "--int-sigma", "1.4e4",
       "--int-g-c", "1", "--energy-width", "radius", "--v-h", "0.05", "--record-every", "100", "--delta-max", "2.5e-4",
       "--quiet"]


@pytest.fixture(scope="module")
def plate_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("plate")
    save_packing(generate_packing(0.012, 0.036, 0.0008, 1, progress=False), d / "p.h5")
    assert main(["cracked-plate", "--packing", str(d / "p.h5"), *PLATE, "--save-states-every", "3",
                 "--out", str(d / "run.nc")]) == 0
    return d


@pytest.fixture(scope="module")
def wst_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("wst")
    save_packing(generate_packing(0.04, 0.044, 0.0012, seed=3, progress=False), d / "p.h5")
    assert main(["wst-cohesive", "--packing", str(d / "p.h5"), *WST, "--save-states-every", "30",
                 "--out", str(d / "run.nc")]) == 0
    return d


def check_export(run, out, quasi_static=False):
    """Export ``run`` into ``out``; every VTU file read back with meshio equals the run's saved states. A
    quasi-static run's state of event k is the point just before that event's break (broken: the events < k)."""
    assert main(["export-vtk", str(run), "--out", str(out)]) == 0
    with xr.open_dataset(run, engine="h5netcdf") as ds:
        d = {k: ds[k].values for k in ds.variables if k.startswith(("state_", "particle_", "break_"))}
        attrs = dict(ds.attrs)
    n_states, n = d["state_x"].shape
    start = np.concatenate([[0], np.cumsum(d["state_contact_count"])])
    prov = json.loads((out / "provenance.json").read_text())
    assert len(prov["states"]) == n_states and prov["run_provenance"]["seed"] == attrs["seed"]
    for kind in ("particles", "contacts"):
        pvd = (out / f"{kind}.pvd").read_text()
        assert pvd.count("<DataSet ") == n_states and "git commit" in pvd
    n_broken = []
    for k in range(n_states):
        parts = meshio.read(out / f"particles_{k:04d}.vtu")
        assert parts.points.shape == (n, 3) and len(parts.cells_dict["vertex"]) == n
        np.testing.assert_array_equal(parts.points[:, 0], d["state_x"][k])
        np.testing.assert_array_equal(parts.points[:, 1], d["state_y"][k])
        assert np.all(parts.points[:, 2] == 0.0)
        np.testing.assert_array_equal(parts.point_data["radius"], d["particle_r"])
        np.testing.assert_array_equal(parts.point_data["displacement"][:, 0], d["state_x"][k] - d["particle_x0"])
        np.testing.assert_array_equal(parts.point_data["rotation"], d["state_theta"][k] - d["particle_theta0"])
        np.testing.assert_array_equal(parts.point_data["material"], d["particle_material"])
        assert int(parts.field_data["step"][0]) == d["state_step"][k]
        assert json.loads(bytes(parts.field_data["provenance_json"]).decode())["git_commit"] == attrs["git_commit"]
        con = meshio.read(out / f"contacts_{k:04d}.vtu")
        sl = slice(start[k], start[k + 1])
        lines = con.cells_dict["line"]
        assert con.points.shape == (n, 3) and lines.shape == (d["state_contact_count"][k], 2)
        np.testing.assert_array_equal(lines[:, 0], d["state_contact_i"][sl])
        np.testing.assert_array_equal(lines[:, 1], d["state_contact_j"][sl])
        for name, var in (("normal_force", "fn"), ("shear_force", "fs"), ("damage", "damage"), ("broken", "broken"),
                          ("law", "law"), ("material", "material")):
            np.testing.assert_array_equal(con.cell_data_dict[name]["line"], d[f"state_contact_{var}"][sl])
        # the broken contacts are the run's breaks up to the state's step (the WST's file has no break steps:
        # they only grow): the crack
        broken = con.cell_data_dict["broken"]["line"]
        n_broken.append(np.count_nonzero(broken))
        if "break_step" in d:
            before = d["break_step"] < d["state_step"][k] if quasi_static else d["break_step"] <= d["state_step"][k]
            assert n_broken[-1] == np.count_nonzero(before)
        assert np.all(con.cell_data_dict["damage"]["line"][broken == 1] == 1.0)
    end = int(np.nonzero(d["state_is_end"])[0][0])
    assert np.all(np.diff(n_broken) >= 0) and n_broken[end] == d["break_x"].size > 0
    return d


def test_cracked_plate_states_and_export(plate_run, tmp_path):
    run = plate_run / "run.nc"
    d = check_export(run, tmp_path / "vtk")
    with xr.open_dataset(run, engine="h5netcdf") as ds:
        stress, step = ds["stress"].values, ds["step"].values
        e_cmod, t = float(ds.attrs["e_cmod"]), float(ds.attrs["thickness"])
    n_rec = step.size
    # every 3rd record (0, 3, 6, ...), the peak and the end, by step; the peak is the record of Sigma_max
    peak = int(np.nonzero(d["state_is_peak"])[0][0])
    assert d["state_record"][peak] == int(np.argmax(stress)) and d["state_step"][peak] == step[np.argmax(stress)]
    assert set(range(0, n_rec, 3)) <= set(d["state_record"].tolist()) and d["state_record"][-1] == n_rec - 1
    assert d["state_is_end"][-1] == 1 and np.all(np.diff(d["state_step"]) > 0)
    # forces and positions of one state belong together: an intact bond carries fn = kn delta_n (eq 3.5) of
    # the state's positions to the last step's motion (the force loop runs before the step's integration):
    # measured at most 1.5 % of the largest bond force, median 0.1 %; a record (200 steps) apart: order 100 %
    k, start = peak, int(np.sum(d["state_contact_count"][:peak]))
    sl = slice(start, start + d["state_contact_count"][k])
    i, j = d["state_contact_i"][sl], d["state_contact_j"][sl]
    x, y, r = d["state_x"][k], d["state_y"][k], d["particle_r"]
    bond = d["state_contact_law"][sl] == 1
    kn = e_cmod * t * 2 * np.minimum(r[i], r[j]) / (r[i] + r[j])
    fn = kn * (np.hypot(x[j] - x[i], y[j] - y[i]) - r[i] - r[j])
    fn_state = d["state_contact_fn"][sl]
    assert bond.sum() > 0.9 * bond.size
    err = np.abs(fn[bond] - fn_state[bond]) / np.max(np.abs(fn_state[bond]))
    assert np.max(err) < 0.05 and np.median(err) < 0.005


def test_wst_states_and_export(wst_run, tmp_path):
    run = wst_run / "run.nc"
    d = check_export(run, tmp_path / "vtk")
    with xr.open_dataset(run, engine="h5netcdf") as ds:
        f_h, x_end, y_end = ds["F_h"].values, ds["x"].values, ds["y"].values
        contact_material = ds["contact_material"].values
    peak = int(np.nonzero(d["state_is_peak"])[0][0])
    assert d["state_record"][peak] == int(np.argmax(f_h))
    # the end state is the run's final configuration; the crack runs in the interface band (material 1)
    np.testing.assert_array_equal(d["state_x"][-1], x_end)
    np.testing.assert_array_equal(d["state_y"][-1], y_end)
    count = d["state_contact_count"]
    end = slice(int(count[:-1].sum()), int(count.sum()))
    broken = d["state_contact_broken"][end] == 1
    assert broken.any() and np.all(d["state_contact_material"][end][broken] == 1)
    assert list(contact_material) == ["ac", "interface"]  # the run's own variables stay as they were


def test_states_do_not_change_the_run_and_export_is_deterministic(plate_run, tmp_path):
    """A run with only the default states (the peak and the end) has the same variables as one saving every
    3rd record, apart from the states; two exports of one run give the same bytes."""
    base = tmp_path / "base.nc"
    assert main(["cracked-plate", "--packing", str(plate_run / "p.h5"), *PLATE, "--out", str(base)]) == 0
    with xr.open_dataset(base, engine="h5netcdf") as a, xr.open_dataset(plate_run / "run.nc", engine="h5netcdf") as b:
        own = [k for k in a.variables if not k.startswith(("state_", "particle_"))]
        assert "stress" in own and "break_x" in own
        for k in own:
            np.testing.assert_array_equal(a[k].values, b[k].values)
        assert a.sizes["state"] == 2 and a["state_is_peak"].values.tolist() == [1, 0]
        assert a["state_is_end"].values.tolist() == [0, 1]
    main(["export-vtk", str(base), "--out", str(tmp_path / "e1")])
    main(["export-vtk", str(base), "--out", str(tmp_path / "e2")])
    for f in sorted((tmp_path / "e1").iterdir()):
        if f.name != "provenance.json":  # it names its own output directory
            assert f.read_bytes() == (tmp_path / "e2" / f.name).read_bytes(), f.name


def test_bad_input_names_the_key(plate_run, tmp_path, capsys):
    out = tmp_path / "bad.nc"
    assert main(["cracked-plate", "--packing", str(plate_run / "p.h5"), *PLATE, "--save-states-every", "0",
                 "--out", str(out)]) == 2
    assert "save_states_every = 0" in capsys.readouterr().err and not out.exists()
    assert main(["export-vtk", str(tmp_path / "none.nc"), "--out", str(tmp_path / "v")]) == 2
    xr.Dataset({"stress": ("record", np.zeros(3))}).to_netcdf(tmp_path / "old.nc", engine="h5netcdf")
    assert main(["export-vtk", str(tmp_path / "old.nc"), "--out", str(tmp_path / "v")]) == 2
    err = capsys.readouterr().err
    assert "no such file" in err and "no saved states" in err and not (tmp_path / "v").exists()


# ----------------------------------------------------------------------------- quasi-static runs
@pytest.fixture(scope="module")
def plate_qs_run(plate_run):
    args = [a for a in PLATE if a not in ("--velocity", "0.05")]
    assert main(["cracked-plate", "--packing", str(plate_run / "p.h5"), *args, "--solver", "quasi-static",
                 "--out", str(plate_run / "qs.nc")]) == 0
    return plate_run / "qs.nc"


def test_quasi_static_plate_saves_every_nth_event(plate_run, plate_qs_run, tmp_path):
    """cracked-plate --solver quasi-static --save-states-every 2: events 0, 2, 4, ..., the peak and the end;
    the curve is the run's without them."""
    args = [a for a in PLATE if a not in ("--velocity", "0.05")]
    out = tmp_path / "every.nc"
    assert main(["cracked-plate", "--packing", str(plate_run / "p.h5"), *args, "--solver", "quasi-static",
                 "--save-states-every", "2", "--out", str(out)]) == 0
    with xr.open_dataset(out, engine="h5netcdf") as a, xr.open_dataset(plate_qs_run, engine="h5netcdf") as b:
        np.testing.assert_array_equal(a["stress"].values, b["stress"].values)
        n_events = int(a.attrs["n_events"])
    d = check_export(out, tmp_path / "vtk", quasi_static=True)
    assert set(range(0, n_events, 2)) <= set(d["state_step"].tolist()) <= set(range(n_events + 1))
    assert n_events in d["state_step"].tolist() and d["state_is_peak"].sum() == 1


def test_quasi_static_plate_states_are_the_equilibrium_at_the_peak_and_the_end(plate_qs_run, tmp_path):
    """The states of a quasi-static plate: the peak event's equilibrium (the path's largest stress, before its
    break) and the envelope's last point; no time (NaN), the event index as step and ParaView's time. Their
    forces are the linear network's of their own positions: an intact bond carries kn x its normal opening
    (eq 3.5, small displacements), to rounding."""
    d = check_export(plate_qs_run, tmp_path / "vtk", quasi_static=True)
    with xr.open_dataset(plate_qs_run, engine="h5netcdf") as ds:
        stress = ds["stress"].values
        e_cmod, t, n_events = float(ds.attrs["e_cmod"]), float(ds.attrs["thickness"]), int(ds.sizes["break"])
        sigma_max = float(ds["sigma_max"].values)
    assert d["state_is_peak"].tolist() == [1, 0] and d["state_is_end"].tolist() == [0, 1]
    assert np.all(np.isnan(d["state_time"]))
    peak = 0
    # the peak state is the envelope point just before the peak event (record 1 + 2 k), the end the last point
    assert d["state_record"][peak] == 1 + 2 * d["state_step"][peak] and d["state_record"][1] == stress.size - 1
    assert stress[d["state_record"][peak]] >= 0.999 * sigma_max
    pvd = (tmp_path / "vtk" / "contacts.pvd").read_text()
    assert f'timestep="{float(d["state_step"][1])!r}"' in pvd
    sl = slice(0, d["state_contact_count"][peak])
    i, j = d["state_contact_i"][sl], d["state_contact_j"][sl]
    x, y, r = d["state_x"][peak], d["state_y"][peak], d["particle_r"]
    x0, y0 = d["particle_x0"], d["particle_y0"]
    intact = (d["state_contact_law"][sl] == 1) & (d["state_contact_broken"][sl] == 0)
    kn = e_cmod * t * 2 * np.minimum(r[i], r[j]) / (r[i] + r[j])
    nx, ny = x0[j] - x0[i], y0[j] - y0[i]
    ln = np.hypot(nx, ny)
    opening = ((x[j] - x0[j] - x[i] + x0[i]) * nx + (y[j] - y0[j] - y[i] + y0[i]) * ny) / ln
    fn = d["state_contact_fn"][sl]
    assert intact.sum() > 0.9 * intact.size
    np.testing.assert_allclose(fn[intact], kn[intact] * opening[intact], rtol=1e-6,
                               atol=1e-9 * np.max(np.abs(fn)))
    assert n_events > 0


def wst_qs_args():
    """WST's options without the explicit engine's (the quasi-static solver refuses them)."""
    drop = {"--v-h": 1, "--record-every": 1}
    args, skip = [], 0
    for a in WST:
        if skip:
            skip -= 1
        elif a in drop:
            skip = drop[a]
        else:
            args.append(a)
    return [*args, "--solver", "quasi-static", "--n-teeth", "8"]


@pytest.fixture(scope="module")
def wst_qs_run(wst_run):
    assert main(["wst-cohesive", "--packing", str(wst_run / "p.h5"), *wst_qs_args(), "--out",
                 str(wst_run / "qs.nc")]) == 0
    return wst_run / "qs.nc"


def test_quasi_static_wst_saves_every_nth_event(wst_run, wst_qs_run, tmp_path):
    """--save-states-every N with the quasi-static solver: the equilibrium of events 0, N, 2N, ... besides the
    peak and the end, each at its envelope record 1 + 2 k; the path is the run's without them, number for
    number."""
    out = tmp_path / "every.nc"
    assert main(["wst-cohesive", "--packing", str(wst_run / "p.h5"), *wst_qs_args(), "--save-states-every", "4",
                 "--out", str(out)]) == 0
    with xr.open_dataset(out, engine="h5netcdf") as a, xr.open_dataset(wst_qs_run, engine="h5netcdf") as b:
        np.testing.assert_array_equal(a["F_h"].values, b["F_h"].values)
        np.testing.assert_array_equal(a["path_F_h"].values, b["path_F_h"].values)
        n_events = a.sizes["event"]
        peak = int(np.argmax(a["path_F_h"].values))
    d = check_export(out, tmp_path / "vtk", quasi_static=True)
    steps = d["state_step"].tolist()
    assert sorted(set(steps)) == sorted(set(range(0, n_events, 4)) | {peak, n_events})
    nth = ~(d["state_is_peak"].astype(bool) | d["state_is_end"].astype(bool))
    assert np.all(d["state_record"][nth] == 1 + 2 * d["state_step"][nth]) and nth.sum() >= 2


def test_quasi_static_wst_states(wst_qs_run, tmp_path):
    """The quasi-static interface WST's states: the peak (the path's F_h,max) and the end, the crack in the
    interface band, the damaged contacts' D in (0, 1), the closed plate contacts in compression."""
    d = check_export(wst_qs_run, tmp_path / "vtk", quasi_static=True)
    with xr.open_dataset(wst_qs_run, engine="h5netcdf") as ds:
        path_f = ds["path_F_h"].values
        f_h = ds["F_h"].values
    peak = int(np.nonzero(d["state_is_peak"])[0][0])
    assert d["state_step"][peak] == int(np.argmax(path_f)) and d["state_record"][-1] == 2 * path_f.size
    assert f_h.size >= d["state_record"][-1] + 1
    count = d["state_contact_count"]
    end = slice(int(count[:-1].sum()), int(count.sum()))
    broken = d["state_contact_broken"][end] == 1
    assert broken.any() and np.all(d["state_contact_material"][end][broken] == 1)
    dmg = d["state_contact_damage"][end]
    assert np.any((dmg > 0) & (dmg < 1)) and np.all((dmg >= 0) & (dmg <= 1))
    plate = d["state_contact_law"][end] == 0
    assert plate.any() and np.all(d["state_contact_fn"][end][plate] <= 0.0)
