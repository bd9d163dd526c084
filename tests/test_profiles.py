"""The SLURM workflow profile plans the workflow (dry run; no cluster needed)."""

import os
import subprocess

import yaml
from wfhelpers import REPO, snakemake_command

PROFILE = REPO / "workflow" / "profiles" / "slurm"


def test_slurm_profile_selects_the_executor_and_resources():
    cfg = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert cfg["executor"] == "slurm"
    assert {"mem_mb", "runtime"} <= set(cfg["default-resources"])


def test_slurm_profile_dry_run_plans_every_chapter(tmp_path):
    (tmp_path / "cfg.yaml").write_text((REPO / "config" / "quick.yaml").read_text())
    cmd = snakemake_command(tmp_path, "--workflow-profile", str(PROFILE), "-n", "all")
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert f"Using workflow specific profile {PROFILE}" in out
    stats = {ln.split()[0] for ln in out.splitlines() if ln.strip()}  # incl. the Job stats
    for chapter in ("chapter2", "chapter3", "chapter4", "chapter5"):
        assert any(s.startswith(f"{chapter}_") or s.startswith(f"solve_{chapter}")
                   for s in stats), chapter
    assert not (tmp_path / "results" / "chapter2").exists()  # a dry run computes nothing
