"""Hostile input (issue 10): every bad input stops before any computation with one line
``vbi: error: <key>: <rule>`` (exit status 2 at the CLI, a ConfigError in Python), leaves
nothing behind, and is refused quickly.

One table, :data:`HOSTILE`, run through the CLI in-process (``vbi.cli.main``) and, where the
input is a case mapping, through the Python API (``vbi.build_model`` for case-level rules,
``vbi.methods.run_method`` for all). Output-place cases make their FIFOs, symlinks, devices and
files in ``tmp_path``. A few things need a real process (Ctrl-C at start-up, the exit status
of ``python -m vbi.cli``, the workflow's config loading) and have their own tests below.
"""

from __future__ import annotations

import copy
import math
import os
import signal
import stat
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml

from vbi.cli import main
from vbi.config import ConfigError, load_case, load_configfiles
from vbi.io import make_dataset, write_dataset

ROOT = Path(__file__).resolve().parents[1]
TIME_BOUND = 15.0  # s, per refusal: "no hang", generous for a loaded machine (measured: < 0.1 s)

QC = {"model": "quarter_car", "m_s": 1600.0, "m_u": 160.0, "k_s": 1.8e5, "c_s": 960.0,
      "k_t": 7.2e7, "c_t": 960.0}
HC = {"model": "half_car", "m1": 1000.0, "m2": 1500.0, "m_v": 17800.0, "I_v": 1.5e5,
      "k_s1": 2.5e6, "k_s2": 4.2e6, "k_t1": 5.2e6, "k_t2": 7.2e6, "c_s1": 9000.0,
      "c_s2": 9600.0, "c_t1": 920.0, "c_t2": 960.0, "a1": 0.52, "a2": 0.48, "S": 4.27}
#: a valid quick case: 40 m span crossed in 2 s, 40 steps, 3 modes; random and interval
BASE = {
    "vehicle": QC,
    "bridge": {"L": 40.0, "E": 3.2e10, "I": 0.15, "rho": 5200.0, "zeta": 0.05, "n_modes": 3},
    "speed": 20.0, "dt": 0.05, "seed": 3,
    "random": {"m_s": {"cov": 0.05}}, "interval": {"k_s": {"icr": 0.1}},
    "samples": {"mc": 50, "hsm_outer": 8, "hsm_inner": 20, "pso_particles": 4,
                "pso_iterations": 3},
}
DROP = object()


@pytest.fixture(autouse=True)
def _budget(monkeypatch):
    """The same memory budget on every machine (the default is half the physical memory)."""
    monkeypatch.setenv("VBI_MEMORY_BUDGET", "8G")


@dataclass
class Bad:
    """One hostile input: ``edit`` (dotted key -> value or DROP) of :data:`BASE`, or a YAML
    ``text``; ``key`` the key the error must name (``{case}``: the case file, ``{out}``: the
    output path given); ``level``: ``case`` (build_model refuses it too), ``method``
    (run_method), ``cli`` (only the command line applies: files, options, output places)."""

    id: str
    key: str
    edit: dict = field(default_factory=dict)
    method: str = "deterministic"
    text: str | None = None
    level: str = "case"
    argv: tuple = ()
    out: str = "out.nc"  # the -o argument, relative to tmp_path
    setup: object = None  # fn(tmp_path) run before (makes FIFOs, links, files)
    root_only: bool = False
    skip_root: bool = False


def _edited(edit: dict) -> dict:
    case = copy.deepcopy(BASE)
    for dotted, value in edit.items():
        *path, last = dotted.split(".")
        cur = case
        for p in path:
            cur = cur.setdefault(p, {})
        if value is DROP:
            cur.pop(last, None)
        else:
            cur[last] = copy.deepcopy(value)
    return case


def _alias_bomb(levels: int = 9) -> str:
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def _mkfifo(name):
    return lambda d: os.mkfifo(d / name)


def _symlink(name, target):
    def make(d):
        os.symlink(d / target if target else "/nonexistent/nowhere", d / name)
    return make


def _file(name, text="x"):
    return lambda d: (d / name).write_text(text)


def _dir(name):
    return lambda d: (d / name).mkdir()


def _chardev(name):
    return lambda d: os.mknod(d / name, stat.S_IFCHR | 0o666, os.makedev(1, 3))


def _readonly_dir(name):
    def make(d):
        (d / name).mkdir()
        os.chmod(d / name, 0o555)
    return make


def _link_to_fifo(d):
    os.mkfifo(d / "pipe")
    os.symlink(d / "pipe", d / "link.nc")


HALF = {"vehicle": HC, "random": {"E": {"cov": 0.05}}, "interval": {"m1": {"icr": 0.1}}}
HOSTILE = [
    # ---- physics out of range (the Python API accepted these) ---------------------------
    Bad("negative_mass", "case.vehicle.m_s", {"vehicle.m_s": -1600.0}),
    Bad("zero_mass", "case.vehicle.m_u", {"vehicle.m_u": 0}),
    Bad("nan_modulus", "case.bridge.E", {"bridge.E": math.nan}),
    Bad("inf_speed", "case.speed", {"speed": math.inf}),
    Bad("x_beyond_span", "case.x", {"x": 45.0}),
    Bad("x_at_support", "case.x", {"x": 40.0}),
    Bad("negative_speed", "case.speed", {"speed": -20.0}),
    Bad("zero_dt", "case.dt", {"dt": 0.0}),
    Bad("dt_near_crossing", "case.dt", {"dt": 1.9}),  # 3 points: peak 100x too small
    Bad("dt_19_steps", "case.dt", {"dt": 2.0 / 19}),
    Bad("zeta_one", "case.bridge.zeta", {"bridge.zeta": 1.0}),
    Bad("negative_damper", "case.vehicle.c_s", {"vehicle.c_s": -1.0}),
    Bad("a1_a2_sum", "case.vehicle.a2", {**HALF, "vehicle.a2": 0.5}),
    Bad("contact_quarter_car", "case.vehicle.contact", {"vehicle.contact": "axles"}),
    Bad("missing_parameter", "case.vehicle.k_t", {"vehicle.k_t": DROP}),
    Bad("missing_bridge", "case.bridge", {"bridge": DROP}),
    Bad("modulus_1e300", "case.bridge", {"bridge.E": 1e300}),
    Bad("stiffness_1e-300", "case.bridge", {"bridge.I": 1e-300}),
    Bad("overflowing_road_force", "case", {"vehicle.k_t": 1e300, "vehicle.c_t": 1e300,
                                           "road": {"A_r": 1e10, "n_harmonics": 10}},
        level="result"),
    Bad("unknown_key", "case.colour", {"colour": "red"}),
    Bad("typo_key", "case.sped", {"sped": 20.0}),
    # ---- wrong types, one number rule ---------------------------------------------------------
    Bad("quoted_int", "case.vehicle.m_s", {"vehicle.m_s": "1600"}),
    Bad("quoted_float", "case.vehicle.m_s", {"vehicle.m_s": "1.6e3"}),
    Bad("bool_number", "case.speed", {"speed": True}),
    Bad("list_number", "case.dt", {"dt": [0.05]}),
    Bad("null_number", "case.bridge.I", {"bridge.I": None}),
    Bad("methods_string", "case.methods", {"methods": "mcsm"}),
    Bad("samples_float", "case.samples.mc", {"samples.mc": 10.5}),
    Bad("vehicle_list", "case.vehicle", {"vehicle": [1, 2]}),
    # ---- uncertain parameters -------------------------------------------------------------
    Bad("negative_cov", "case.random.m_s.cov", {"random.m_s.cov": -0.1}),
    Bad("icr_one", "case.interval.k_s.icr", {"interval.k_s.icr": 1.0}),
    Bad("cov_1e6", "case.random.m_s.cov", {"random.m_s.cov": 1e6}, method="rvfmm"),
    Bad("cov_half_gaussian_negative", "case.random.E.cov", {"random.E": {"cov": 0.5}}),
    Bad("cov_mc_draws_negative", "case.random.m_s.cov",
        {"random.m_s.cov": 0.2, "samples.mc": 10**6}, method="mcsm", level="method"),
    Bad("unknown_random_parameter", "case.random.m_v", {"random.m_v": {"cov": 0.1}}),
    Bad("random_and_interval", "case.interval.m_s", {"interval.m_s": {"icr": 0.1}}),
    Bad("zeta_interval_above_one", "case.interval.zeta.icr",
        {"bridge.zeta": 0.6, "interval.zeta": {"icr": 0.9}}),
    # ---- methods and the samples their statistics need --------------------------------------
    Bad("unknown_method", "case.methods[0]", {"methods": ["montecarlo"]}),
    Bad("cli_unknown_method", "--method", method="mcs", level="cli"),
    Bad("method_needs_interval", "--method", {"interval": {}}, method="iam", level="method"),
    Bad("hsm_needs_random", "--method", {"random": {}}, method="hsm", level="method"),
    Bad("mc_one_sample", "case.samples.mc", {"samples.mc": 1}, method="mcsm", level="method"),
    Bad("hsm_inner_one", "case.samples.hsm_inner", {"samples.hsm_inner": 1}, method="hsm",
        level="method"),
    Bad("hsm_outer_zero", "case.samples.hsm_outer", {"samples.hsm_outer": 0}),
    Bad("pso_zero", "case.samples.pso_particles", {"samples.pso_particles": 0}),
    Bad("n_elements_decoupled", "case.bridge.n_elements", {"bridge.n_elements": 10}),
    Bad("n_modes_over_fe_dofs", "case.bridge.n_modes",
        {"solver": "coupled", "bridge.n_elements": 1}),
    Bad("rayleigh_without_fe", "case.bridge.damping", {"bridge.damping": "rayleigh"}),
    Bad("newmark_beta_zero", "case.newmark.beta", {"solver": "coupled", "newmark.beta": 0.0}),
    Bad("newmark_unstable", "case.dt",
        {"solver": "coupled", "newmark": {"beta": 0.01, "gamma": 0.5}, "bridge.n_modes": 3,
         "dt": 0.05}),
    Bad("lhnpso_times_beyond", "case.times[1]", {"times": [1.0, 30.0]}, method="lhnpso"),
    Bad("lhnpso_no_time_left", "case.times", {"speed": 50.0, "dt": 0.02}, method="lhnpso",
        level="method"),
    Bad("negative_time", "case.times[0]", {"times": [-1.0]}),
    Bad("road_both", "case.road", {"road": {"A_r": 2e-6, "class": "A"}}),
    Bad("road_class", "case.road.class", {"road": {"class": "Z"}}),
    # ---- seeds -------------------------------------------------------------------------------
    Bad("seed_2_64", "case.seed", {"seed": 2**64}),
    Bad("seed_2_63", "case.seed", {"seed": 2**63}),
    Bad("seed_negative", "case.seed", {"seed": -1}),
    Bad("road_seed_2_64", "case.road.seed", {"road": {"A_r": 2e-6, "seed": 2**64}}),
    Bad("cli_seed_2_64", "--seed", argv=("--seed", str(2**64)), level="cli"),
    # ---- sizes: memory and work predicted and refused, naming the key ------------------------
    Bad("mc_1e12", "case.samples.mc", {"samples.mc": 10**12}, method="mcsm", level="method"),
    Bad("n_modes_1e7", "case.bridge.n_modes", {"bridge.n_modes": 10**7}),
    Bad("dt_1e-7", "case.dt", {"dt": 1e-7, "speed": 5.0, "bridge.n_modes": 10}),
    Bad("speed_1e-6", "case.speed", {"speed": 1e-6}),
    Bad("n_harmonics_1e8", "case.road.n_harmonics",
        {"road": {"A_r": 2e-6, "n_harmonics": 10**8}}),
    Bad("n_elements_1e5", "case.bridge.n_elements",
        {"solver": "coupled", "bridge.n_elements": 10**5}),
    Bad("hsm_outer_1e9", "case.samples.hsm_outer", {"samples.hsm_outer": 10**9}, method="hsm",
        level="method"),
    Bad("hsm_inner_1e9", "case.samples.hsm_inner", {"samples.hsm_inner": 10**9}, method="hsm",
        level="method"),
    Bad("pso_particles_1e8", "case.samples.pso_particles",
        {"samples.pso_particles": 10**8, "times": [1.0]}, method="lhnpso", level="method"),
    Bad("pso_iterations_1e10", "case.samples.pso_iterations",
        {"samples.pso_iterations": 10**10, "times": [1.0]}, method="lhnpso", level="method"),
    Bad("lhs_1e9", "case.samples.mc", {"samples.mc": 10**9, "sampler": "lhs"}, method="mcsm",
        level="method"),
    # 2^16 vertices of a 200-step history (each distinct bridge is computed once, so on the
    # 40-step base grid the 16 bridges' vertices would fit the budget)
    Bad("vertex_2_16", "case.interval",
        {"vehicle": HC, "random": {}, "dt": 0.01, "interval": {k: {"icr": 0.1} for k in (
            "m1", "m2", "m_v", "I_v", "k_s1", "k_s2", "k_t1", "k_t2", "c_s1", "c_s2", "c_t1",
            "c_t2", "E", "I", "rho", "zeta")}}, method="vertex", level="method"),
    # ---- files that are not plain YAML ----------------------------------------------------
    Bad("python_tag", "{case}", text="vehicle: !!python/object/apply:os.system ['echo x']\n",
        level="cli"),
    Bad("duplicate_key", "{case}", text="speed: 5.0\nspeed: 6.0\n", level="cli"),
    Bad("alias_bomb", "{case}", text=_alias_bomb(9), level="cli"),
    Bad("deep_nesting", "{case}", text="a: " + "[" * 3000 + "]" * 3000 + "\n", level="cli"),
    Bad("deep_mapping", "{case}", text="".join("  " * i + f"k{i}:\n" for i in range(500))
        + "  " * 500 + "v: 1\n", level="cli"),
    Bad("recursive_alias", "{case}", text="a: &a [1, *a]\n", level="cli"),
    Bad("yaml_nan", "case.bridge.E", text=None, edit={"bridge.E": float("nan")}),
    Bad("not_yaml", "{case}", text="vehicle: [1, 2\n", level="cli"),
    Bad("not_utf8", "{case}", text="\udcff", level="cli"),
    Bad("empty_file", "case", text="", level="cli"),
    Bad("list_file", "case", text="- 1\n- 2\n", level="cli"),
    Bad("huge_file", "{case}", text="#" * (17 * 2**20) + "\n", level="cli"),
    Bad("case_is_fifo", "{case}", level="cli", setup="fifo_case"),
    Bad("case_is_dir", "{case}", level="cli", setup="dir_case"),
    Bad("case_missing", "{case}", level="cli", setup="missing_case"),
    # ---- output places ----------------------------------------------------------------------
    Bad("out_is_input", "-o", out="case.yaml", level="cli"),
    Bad("out_is_directory", "-o", out="adir", setup=_dir("adir"), level="cli"),
    Bad("out_trailing_slash", "-o", out="newdir/", level="cli"),
    Bad("out_parent_missing", "-o", out="nodir/out.nc", level="cli"),
    Bad("out_parent_is_file", "-o", out="afile/out.nc", setup=_file("afile"), level="cli"),
    Bad("out_parents_under_file", "-o", out="afile/sub/out.nc", setup=_file("afile"),
        argv=("--parents",), level="cli"),
    Bad("out_fifo", "-o", out="pipe.nc", setup=_mkfifo("pipe.nc"), level="cli"),
    Bad("out_device", "-o", out="null.nc", setup=_chardev("null.nc"), level="cli",
        root_only=True),
    Bad("out_dangling_symlink", "-o", out="link.nc", setup=_symlink("link.nc", None),
        level="cli"),
    Bad("out_symlink_to_dir", "-o", out="link.nc",
        setup=lambda d: (_dir("adir")(d), _symlink("link.nc", "adir")(d)), level="cli"),
    Bad("out_symlink_to_fifo", "-o", out="link.nc", setup=_link_to_fifo, level="cli"),
    Bad("out_symlink_to_input", "-o", out="link.nc", setup=_symlink("link.nc", "case.yaml"),
        level="cli"),
    Bad("out_name_too_long", "-o", out="x" * 300 + ".nc", level="cli"),
    Bad("out_readonly_dir", "-o", out="ro/out.nc", setup=_readonly_dir("ro"), level="cli",
        skip_root=True),
    # ---- options --------------------------------------------------------------------------------
    Bad("no_method", "--method", method=None, level="cli"),
]


class _Dumper(yaml.SafeDumper):
    """Quote every string, so that "1.6e3" stays a string for a YAML 1.2 reader too."""


_Dumper.add_representer(str, lambda d, v: d.represent_scalar("tag:yaml.org,2002:str", v,
                                                             style='"'))


def dump(case) -> str:
    return yaml.dump(case, Dumper=_Dumper, sort_keys=False)


def _write_case(tmp_path: Path, bad: Bad) -> Path:
    p = tmp_path / "case.yaml"
    if bad.setup == "fifo_case":
        os.mkfifo(p)
    elif bad.setup == "dir_case":
        p.mkdir()
    elif bad.setup == "missing_case":
        pass
    elif bad.text is not None:
        if bad.text == "\udcff":
            p.write_bytes(b"speed: \xff\xfe\n")
        else:
            p.write_text(bad.text)
    else:
        p.write_text(dump(_edited(bad.edit)))
    return p


def _files(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


@pytest.mark.parametrize("bad", HOSTILE, ids=[b.id for b in HOSTILE])
def test_cli_refuses(bad: Bad, tmp_path, capsys):
    if bad.root_only and os.geteuid() != 0:
        pytest.skip("making a device node needs root")
    if bad.skip_root and os.geteuid() == 0:
        pytest.skip("running as root: a read-only directory does not stop root (the probe "
                    "would write); covered for other users only")
    case_file = _write_case(tmp_path, bad)
    if callable(bad.setup):
        bad.setup(tmp_path)
    before = _files(tmp_path)
    out = str(tmp_path / bad.out) + ("/" if bad.out.endswith("/") else "")
    argv = ["run", str(case_file), "-o", out, "--no-progress", *bad.argv]
    if bad.method is not None:
        argv += ["-m", bad.method]
    t0 = time.perf_counter()
    code = main(argv)
    elapsed = time.perf_counter() - t0
    stdout, stderr = capsys.readouterr()
    key = bad.key.format(case=case_file, out=out)
    lines = stderr.strip().splitlines()
    assert code == 2, stderr
    assert stdout == ""
    assert len(lines) == 1, stderr
    assert lines[0].startswith(f"vbi: error: {key}: "), stderr
    assert "Traceback" not in stderr
    assert elapsed < TIME_BOUND, f"{elapsed:.2f} s"
    os.chmod(tmp_path, 0o755)
    assert _files(tmp_path) == before  # no output, no temporary, nothing else
    if bad.out == "link.nc" and (tmp_path / "link.nc").is_symlink():
        assert (tmp_path / "link.nc").is_symlink()  # still a link


API = [b for b in HOSTILE if b.level in ("case", "method", "result")]


@pytest.mark.parametrize("bad", API, ids=[b.id for b in API])
def test_python_api_refuses(bad: Bad, tmp_path):
    from vbi import build_model
    from vbi.methods import run_method

    case = _edited(bad.edit)
    key = bad.key if not bad.key.startswith("--") else "method"
    t0 = time.perf_counter()
    with pytest.raises(ConfigError) as info:
        run_method(case, bad.method)
    assert info.value.key == key, str(info.value)
    assert "\n" not in str(info.value)
    if bad.level == "case":
        with pytest.raises(ConfigError) as info:
            build_model(case)
        assert info.value.key == key, str(info.value)
    assert time.perf_counter() - t0 < TIME_BOUND
    assert list(tmp_path.iterdir()) == []


def test_table_covers_enough_distinct_inputs():
    assert len({b.id for b in HOSTILE}) == len(HOSTILE) >= 60


# ---- the Python API on files and output places ----------------------------------------------
@pytest.fixture(scope="module")
def small_ds():
    return make_dataset(np.arange(3.0), {"deflection": np.zeros(3)}, method="deterministic",
                        case="c", case_config={"a": 1}, seed=0, command="test")


@pytest.mark.parametrize("make, name", [
    (_mkfifo("pipe.nc"), "pipe.nc"), (_dir("adir"), "adir"),
    (_symlink("link.nc", None), "link.nc"), (_file("afile"), "afile/x.nc"),
    (lambda d: None, "missing/x.nc"),
])
def test_write_dataset_refuses(small_ds, tmp_path, make, name):
    make(tmp_path)
    before = _files(tmp_path)
    with pytest.raises(ConfigError) as info:
        write_dataset(small_ds, tmp_path / name)
    assert info.value.key == str(tmp_path / name)
    assert _files(tmp_path) == before


def test_write_dataset_follows_a_symlink_to_a_regular_file(small_ds, tmp_path):
    real = tmp_path / "real.nc"
    real.write_text("old")
    (tmp_path / "link.nc").symlink_to(real)
    write_dataset(small_ds, tmp_path / "link.nc")
    assert (tmp_path / "link.nc").is_symlink()
    assert real.read_bytes()[:4] == b"\x89HDF"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.nc", "real.nc"]


def test_output_mode_follows_the_umask(small_ds, tmp_path):
    old = os.umask(0o027)
    try:
        write_dataset(small_ds, tmp_path / "a.nc")
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "a.nc").st_mode) == 0o640
    old = os.umask(0o022)
    try:
        write_dataset(small_ds, tmp_path / "b.nc")
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "b.nc").st_mode) == 0o644


def test_parents_only_when_asked(small_ds, tmp_path, capsys):
    write_dataset(small_ds, tmp_path / "x" / "y" / "a.nc", parents=True)
    assert (tmp_path / "x" / "y" / "a.nc").is_file()
    case = tmp_path / "case.yaml"
    case.write_text(dump(BASE))
    assert main(["run", str(case), "-m", "deterministic", "-o", str(tmp_path / "n" / "o.nc"),
                 "--no-progress", "--parents"]) == 0
    assert (tmp_path / "n" / "o.nc").is_file()


def test_a_regular_file_is_replaced(tmp_path, capsys):
    case = tmp_path / "case.yaml"
    case.write_text(dump(BASE))
    out = tmp_path / "o.nc"
    out.write_text("an old result")
    assert main(["run", str(case), "-m", "deterministic", "-o", str(out), "--no-progress"]) == 0
    assert out.read_bytes()[:4] == b"\x89HDF"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["case.yaml", "o.nc"]


def test_no_free_space_is_refused_before_computing(tmp_path, capsys, monkeypatch):
    from vbi import limits

    monkeypatch.setattr(limits, "free_bytes", lambda d: 1000)
    case = tmp_path / "case.yaml"
    case.write_text(dump(BASE))
    code = main(["run", str(case), "-m", "mcsm", "-o", str(tmp_path / "o.nc"), "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("vbi: error: -o: the result needs")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["case.yaml"]


def test_free_bytes_is_the_file_systems(tmp_path):
    import shutil

    from vbi import limits

    assert abs(limits.free_bytes(tmp_path) - shutil.disk_usage(tmp_path).free) < 2**26


def test_python_api_nested_and_self_referencing_mappings():
    from vbi.config import validate_case

    deep = {}
    cur = deep
    for _ in range(5000):
        cur["a"] = {}
        cur = cur["a"]
    with pytest.raises(ConfigError, match="nested deeper than 64 levels"):
        validate_case(deep)
    loop = copy.deepcopy(BASE)
    loop["label"] = loop  # a cycle
    with pytest.raises(ConfigError, match="nested deeper"):
        validate_case(loop)
    wide = {"a": [list(range(1000))] * 1000}  # 1e6 values (shared list counted at every use)
    with pytest.raises(ConfigError, match="more than 200000 values"):
        validate_case(wide)


def test_memory_budget_variable(tmp_path, capsys, monkeypatch):
    case = tmp_path / "case.yaml"
    case.write_text(dump(BASE))
    monkeypatch.setenv("VBI_MEMORY_BUDGET", "lots")
    code = main(["validate", str(case)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err == [err[0]] and err[0].startswith(
        "vbi: error: VBI_MEMORY_BUDGET: must be bytes")
    monkeypatch.setenv("VBI_MEMORY_BUDGET", "1k")  # below what the smallest model needs
    code = main(["validate", str(case)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("vbi: error: case.")
    assert "more than the memory budget 1.02 kB (VBI_MEMORY_BUDGET=1k)" in err[0]
    monkeypatch.setenv("VBI_MEMORY_BUDGET", "50%")
    assert main(["validate", str(case)]) == 0


# ---- the workflow's config loading ------------------------------------------------------------
def test_configfiles_duplicate_key_names_file_and_key(tmp_path):
    a = tmp_path / "a.yaml"
    a.write_text("seed: 1\nstudies: {}\n")
    b = tmp_path / "b.yaml"
    b.write_text("seed: 2\nseed: 3\n")
    with pytest.raises(ConfigError) as info:
        load_configfiles([a, b])
    assert info.value.key == str(b) and "duplicate key 'seed'" in info.value.rule


def test_configfiles_merge_like_snakemake(tmp_path):
    a = tmp_path / "a.yaml"
    a.write_text("seed: 1\nx: {p: 1, q: [1, 2], r: {s: 1}}\n")
    b = tmp_path / "b.yaml"
    b.write_text("x: {q: [3], r: {t: 2e5}}\n")
    out = load_configfiles([a, b], overrides={"seed": "7", "x": {"p": "1e5", "u": "text"}})
    assert out == {"seed": 7, "x": {"p": 1e5, "q": [3], "r": {"s": 1, "t": 2e5}, "u": "text"}}
    assert isinstance(out["x"]["r"]["t"], float)


def test_workflow_refuses_a_duplicate_key_in_a_configfile(tmp_path):
    """`snakemake --configfile quick.yaml dup.yaml`: one line naming the file and the key, no
    job planned (Snakemake's own YAML 1.1 loader silently took the last value)."""
    dup = tmp_path / "dup.yaml"
    dup.write_text("seed: 5\nseed: 6\n")
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(tmp_path), "--configfile", str(ROOT / "config" / "config.yaml"),
           str(ROOT / "config" / "quick.yaml"), str(dup), "-n", "chapter2"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode != 0
    lines = [ln for ln in (r.stdout + r.stderr).splitlines() if ln.startswith("vbi: error: ")]
    assert lines == [f"vbi: error: {dup}: not plain YAML data: found duplicate key 'seed' "
                     "(line 2, column 1)"], r.stderr[-2000:]
    assert "Traceback" not in r.stderr and not (tmp_path / "results").exists()


# ---- real processes ---------------------------------------------------------------------------
def _env():
    return dict(os.environ, PYTHONPATH=str(ROOT / "src") + os.pathsep
                + os.environ.get("PYTHONPATH", ""))


def test_subprocess_alias_bomb_exit_2_one_line(tmp_path):
    p = tmp_path / "bomb.yaml"
    p.write_text(_alias_bomb(9))
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "vbi.cli", "validate", str(p)],
                       capture_output=True, text=True, timeout=60, env=_env())
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [
        f"vbi: error: {p}: refused: expands to more than 200000 values (aliases counted at "
        "every use) (line 6, column 5)"]
    assert time.perf_counter() - t0 < 10  # interpreter start-up included


@pytest.mark.parametrize("delay", [0.05, 0.15, 0.4, 1.0, 2.0])
def test_sigint_during_start_up_one_line_exit_130(delay):
    """Ctrl-C while `vbi validate` starts (its imports of numpy/jsonschema/yaml, loading and
    validating the full config): one line, status 130, no traceback. The process reports
    once the interpreter is up and vbi.cli (a few lines, no imports) is loaded; the signal
    comes ``delay`` s later (at least 50 ms: the harness's own line calling main() is not
    vbi's either). (Before that, in the interpreter's own start-up, which takes
    0.1-0.8 s on this shared machine, Python's default handling applies; that is not vbi's.)"""
    code = ("import sys; from vbi.cli import main; sys.stderr.write('ready\\n'); "
            "sys.stderr.flush(); sys.exit(main(sys.argv[1:]))")
    proc = subprocess.Popen([sys.executable, "-c", code, "validate",
                             str(ROOT / "config" / "config.yaml")], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_env(),
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # (SIGINT is ignored in a test run started in the background without job control, and
    # children inherit that: restore the default, as a user's terminal has it)
    assert proc.stderr.readline() == "ready\n"
    time.sleep(delay)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert "Traceback" not in err
    if proc.returncode == 0:  # finished before the signal
        assert out.strip().startswith("ok:")
        return
    assert proc.returncode == 130, err
    assert err.strip().splitlines() == ["vbi: error: interrupted; nothing written"]


def test_sigint_in_process_at_every_stage(tmp_path, capsys, monkeypatch):
    """KeyboardInterrupt raised inside each stage of `vbi run`: one line, 130, nothing left."""
    import vbi.config
    import vbi.io
    import vbi.methods

    case = tmp_path / "case.yaml"
    case.write_text(dump(BASE))

    def boom(*a, **k):
        raise KeyboardInterrupt

    for mod, name in ((vbi.config, "load_yaml"), (vbi.config, "check_method"),
                      (vbi.methods, "run_method"), (vbi.io.xr.Dataset, "to_netcdf")):
        with monkeypatch.context() as m:
            m.setattr(mod, name, boom)
            code = main(["run", str(case), "-m", "mcsm", "-o", str(tmp_path / "o.nc"),
                         "--no-progress"])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 130 and err == ["vbi: error: interrupted; nothing written"], name
        assert sorted(p.name for p in tmp_path.iterdir()) == ["case.yaml"], name


def test_load_case_api_refuses_the_bomb_quickly(tmp_path):
    p = tmp_path / "bomb.yaml"
    p.write_text(_alias_bomb(12))
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match="expands to more than"):
        load_case(p)
    # expanded, 12 levels would take hours; refused it takes milliseconds (5 s: a loaded CI)
    assert time.perf_counter() - t0 < 5.0
