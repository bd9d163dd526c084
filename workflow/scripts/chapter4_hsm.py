"""Hybrid simulation method (HSM) of one Chapter 4 case: one shard, or the merge of all shards
(rules ``chapter4_hsm`` / ``chapter4_hsm_merge``).

``mode: shard`` runs ``vbi.methods.run_method(case, 'hsm', shard=(i, N))``: the i-th of N
contiguous slices of the outer (interval) samples, each with the full inner Monte Carlo of
the random parameters. Every shard draws the same outer sample set and the same inner samples
(seeded, common random numbers), so the bounds over all outer samples are the elementwise
min of the shards' lower and max of their upper bounds: ``mode: merge`` applies
:func:`vbi.uq.hybrid.merge_hsm` and writes ``hsm.nc``, identical to an unsharded run.

Outside Snakemake::

    python workflow/scripts/chapter4_hsm.py shard config/quick.yaml table4_2 OUT.nc [I N]
    python workflow/scripts/chapter4_hsm.py merge OUT.nc SHARD.nc...
"""

import sys
import time

from wfutil import run_logged, setup_logging, workflow_case

VARS = ("mean_lower", "mean_upper", "std_lower", "std_upper")


def run_shard(case: dict, case_id: str, shard, out_path, logger) -> None:
    from vbi.io import write_dataset
    from vbi.methods import run_method

    t0 = time.perf_counter()
    ds = run_method(case, "hsm", case_id=case_id, shard=(int(shard[0]), int(shard[1])))
    write_dataset(ds, out_path)
    logger.info("%s: HSM shard %s of %s (outer %s x inner %s) -> %s, %.2f s", case_id,
                shard[0], shard[1], ds.attrs.get("samples_hsm_outer"),
                ds.attrs.get("samples_hsm_inner"), out_path, time.perf_counter() - t0)


def merge_shards(shard_paths, out_path, logger) -> None:
    import numpy as np

    from vbi.io import read_dataset, write_dataset
    from vbi.uq.hybrid import HSMResult, merge_hsm

    parts = [read_dataset(p) for p in shard_paths]
    shards = sorted(int(p.attrs["shard"].split("/")[0]) for p in parts)
    n = int(parts[0].attrs["shard"].split("/")[1])
    if shards != list(range(n)):
        raise ValueError(f"shards {shards} are not 0..{n - 1} of {n}")
    for p in parts[1:]:
        if not np.array_equal(p["time"].values, parts[0]["time"].values) or any(
                p.attrs.get(k) != parts[0].attrs.get(k)
                for k in ("case", "config_sha256", "seed", "samples_hsm_outer",
                          "samples_hsm_inner")):
            raise ValueError("HSM shards of different cases or settings cannot be merged")
    merged = merge_hsm(HSMResult(*(p[v].values for v in VARS)) for p in parts)
    ds = parts[0].copy()
    for v in VARS:
        ds[v].values[:] = getattr(merged, v)
    ds.attrs["shard"] = f"merged {n}"
    ds.attrs["wall_time_s"] = float(sum(float(p.attrs["wall_time_s"]) for p in parts))
    ds.attrs["wall_time_note"] = f"sum over {n} shard jobs"
    write_dataset(ds, out_path)
    logger.info("merged %d shards -> %s", n, out_path)


def _snakemake_main(smk) -> None:
    logger = setup_logging(smk.log[0] if smk.log else None, "chapter4_hsm")
    if smk.params.mode == "merge":
        run_logged(logger, merge_shards, list(smk.input), smk.output[0], logger)
    else:
        run_logged(logger, run_shard, dict(smk.params.case), smk.params.case_id,
                   list(smk.params.shard), smk.output[0], logger)


def _cli(argv) -> None:
    logger = setup_logging(None, "chapter4_hsm")
    if argv[0] == "merge":
        merge_shards(argv[2:], argv[1], logger)
        return
    from vbi.config import iter_cases, load_config

    _, config, case_id, out, *shard = argv
    case = next(workflow_case(c) for ch, cid, c in iter_cases(load_config(config))
                if ch == "chapter4" and cid == case_id)
    run_shard(case, case_id, [int(x) for x in shard] or [0, 1], out, logger)


if "snakemake" in globals():
    _snakemake_main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    _cli(sys.argv[1:])
