"""Helpers of the workflow tests: run Snakemake on the repo's workflow in a temporary
directory, write (edited) quick configs, read the jobs a dry run plans.

Every run uses ``python -m snakemake --snakefile <repo>/workflow/Snakefile --directory <tmp>
--configfile <tmp>/cfg.yaml`` so nothing is written into the repository.
"""

import os
import re
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
QUICK = REPO / "config" / "quick.yaml"


def snakemake_command(workdir: Path, *args, configfile: str = "cfg.yaml") -> list[str]:
    return [sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "workflow" / "Snakefile"),
            "--directory", str(workdir), "--configfile", str(workdir / configfile), *args]


def snakemake(workdir: Path, *args, configfile: str = "cfg.yaml", timeout: float = 600):
    """Run Snakemake on the repo's Snakefile in ``workdir``; return the CompletedProcess."""
    cmd = snakemake_command(workdir, *args, configfile=configfile)
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                          env=env)


def write_config(path: Path, edit=None) -> dict:
    cfg = yaml.safe_load(QUICK.read_text())
    if edit:
        edit(cfg)
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return cfg


def planned_jobs(output: str) -> list[tuple[str, str]]:
    """``[(rule, wildcards)]`` of the jobs a dry run prints (``rule x:`` / ``localrule x:``)."""
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", "\n" + output):
        m = re.match(r"(?:local)?rule (\w+):", block)
        if m:
            w = re.search(r"^\s+wildcards: (.*)$", block, re.M)
            jobs.append((m.group(1), w.group(1).strip() if w else ""))
    return jobs
