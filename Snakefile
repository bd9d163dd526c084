"""vbi workflow: every study of the config is a target of its name; `all` builds them all.

    snakemake -j2                    # = all (the thesis: studies chapter2 .. chapter5)
    snakemake -j2 chapter4           # one study
    snakemake -j2 all --configfile config/config.yaml config/quick.yaml   # test sizes

The config is validated (vbi's one-line "key: rule" errors, then Snakemake's schema check)
before any rule is defined; the jobs, paths and params come from vbi.workflow.plan, so the
rules below hold no logic of their own. Snakemake applies profiles/default/ to every run.
"""

import os
import sys
from pathlib import Path

# Every job is one single-threaded process (`threads: 1`; -j N runs N of them). A BLAS that
# starts a thread per core in each of them oversubscribes the cores: measured here with
# -j2 on 2 cores, a (50 x 20) @ (20 x 4000) product took 16 ms instead of 0.4 ms. Jobs
# inherit these (set only where the user has not chosen).
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
# glibc serves allocations above its mmap threshold (at most 32 MiB) with fresh pages that
# the kernel zero-fills on first touch and takes back on free: the solvers' large batch
# arrays then cost page faults on every allocation (up to a quarter of a Monte Carlo or HSM
# job, mostly system time). Below 512 MiB from the heap, kept up to 1 GiB when freed: the
# same peak memory, reused.
os.environ.setdefault("MALLOC_MMAP_THRESHOLD_", str(512 * 2**20))
os.environ.setdefault("MALLOC_TRIM_THRESHOLD_", str(2**30))

from snakemake.utils import min_version, validate

from vbi.config import ConfigError, load_configfiles, warnings_to_stderr
from vbi.workflow import plan

min_version("9.0")


configfile: "config/config.yaml"


def _config_files():
    """The config files in Snakemake's order: the `configfile:` above (unless also given on
    the command line, or replaced), then every --configfile."""
    cli = [str(Path(f).absolute()) for f in workflow.config_settings.configfiles]
    if workflow.config_settings.replace_workflow_config:
        return cli
    return [f for f in workflow.configfiles if str(Path(f).absolute()) not in cli] + cli


# vbi reads the files again with its own safe YAML 1.2 loader (duplicate keys, alias bombs and
# deep nesting refused, 3.2e10 a number, a quoted number a string; aliases become copies) and
# merges them as Snakemake does, --config k=v last; then validates and plans: every failure is
# one line "vbi: error: key: rule", every warning "vbi: warning: key: text".
try:
    config.clear()
    config.update(load_configfiles(_config_files(), workflow.config_settings.config))
    with warnings_to_stderr():
        PLAN = plan(config, workflow.basedir)
except ConfigError as err:
    sys.exit(f"vbi: error: {err}")
validate(config, "workflow/schemas/config.schema.yaml")


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/solve.smk"
include: "workflow/rules/products.smk"


rule all:
    """Every study."""
    default_target: True
    input:
        [p for s in PLAN.studies for p in PLAN.study_targets(s)],
        ["results/SUMMARY.md"] if PLAN.summary else [],
