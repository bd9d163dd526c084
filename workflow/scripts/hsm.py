"""Hybrid simulation method (HSM) of one Chapter 4 or 5 case: one shard, or the exact merge of
all shards (rules ``chapter4_hsm`` / ``chapter4_hsm_merge``, ``chapter5_hsm`` /
``chapter5_hsm_merge``).

``mode: shard`` runs ``vbi.methods.run_method(case, 'hsm', shard=(i, N))``: the i-th of N
contiguous slices of the outer samples (the ``2^m`` interval vertices first, then uniform
interior points), each with the full inner Monte Carlo of the random parameters (by
superposition where the model is linear in the load, Chapter 4; else by the nested loop
itself, every outer x inner sample one batched coupled Newmark run, Chapter 5). Every shard
draws the same outer sample set and the same inner samples (seeded, common random numbers),
so the bounds over all outer samples are the elementwise min of the shards' lower and max of
their upper bounds: ``mode: merge`` applies :func:`vbi.uq.hybrid.merge_hsm` and writes
``hsm.nc``. The merge is exact; in the nested loop the result equals an unsharded run bit for
bit when every solver call holds one outer sample (``hsm_inner >= 1000``, hsm's batch) and to
round-off otherwise (several outer samples then share a batched call, grouped from each
shard's first sample).

Outside Snakemake::

    python workflow/scripts/hsm.py shard config/quick.yaml table5_3 OUT.nc [I N]
    python workflow/scripts/hsm.py merge OUT.nc SHARD.nc...
"""

import sys
import time

from wfutil import run_logged, setup_logging, workflow_case

VARS = ("mean_lower", "mean_upper", "std_lower", "std_upper")
#: attributes that must agree between the shards of one HSM
SAME = ("case", "config_sha256", "seed", "samples_hsm_outer", "samples_hsm_inner", "method",
        "vbi_version")


def inner_draw_moments(case: dict, n_inner: int) -> dict:
    """Realised sample mean and std of the inner standard-normal draws, per random parameter
    (attributes ``inner_draw_mean_<name>``, ``inner_draw_std_<name>``).

    A diagnostic of the HSM's own sampling error: every HSM std is, to first order, the exact
    std times the realised std of its dominant draw column (common random numbers make this
    error the same at every time and outer sample). The draws are regenerated as
    :func:`vbi.uq.hybrid.hsm` makes them: ``standard_normal(n_inner, len(random), seed)``,
    columns in the order of the case's ``random`` section.
    """
    from vbi.uq.sampling import standard_normal

    names = list(case.get("random") or {})
    z = standard_normal(n_inner, len(names), int(case.get("seed", 0)))
    out = {}
    for j, k in enumerate(names):
        out[f"inner_draw_mean_{k}"] = float(z[:, j].mean())
        out[f"inner_draw_std_{k}"] = float(z[:, j].std(ddof=1))
    return out


def run_shard(case: dict, case_id: str, shard, out_path, logger) -> None:
    from vbi.io import write_dataset
    from vbi.methods import run_method

    t0 = time.perf_counter()
    ds = run_method(case, "hsm", case_id=case_id, shard=(int(shard[0]), int(shard[1])))
    ds.attrs.update(inner_draw_moments(case, int(ds.attrs["samples_hsm_inner"])))
    write_dataset(ds, out_path)
    logger.info("%s: HSM shard %s of %s (outer %s x inner %s, superposition %s) -> %s, %.2f s",
                case_id, shard[0], shard[1], ds.attrs.get("samples_hsm_outer"),
                ds.attrs.get("samples_hsm_inner"), ds.attrs.get("superposition"), out_path,
                time.perf_counter() - t0)


def merge(parts):
    """Merged Dataset of the shard Datasets ``parts`` (any order); checks they belong together."""
    import numpy as np

    from vbi.uq.hybrid import HSMResult, merge_hsm

    parts = sorted(parts, key=lambda p: int(str(p.attrs["shard"]).split("/")[0]))
    idx = [int(str(p.attrs["shard"]).split("/")[0]) for p in parts]
    n = int(str(parts[0].attrs["shard"]).split("/")[1])
    if idx != list(range(n)):
        raise ValueError(f"HSM shards {idx} are not 0..{n - 1} of {n}")
    for p in parts[1:]:
        if not np.array_equal(p["time"].values, parts[0]["time"].values) or any(
                p.attrs.get(k) != parts[0].attrs.get(k) for k in SAME):
            raise ValueError("HSM shards of different cases or settings cannot be merged")
    merged = merge_hsm(HSMResult(*(p[v].values for v in VARS)) for p in parts)
    ds = parts[0].copy(deep=True)
    for v in VARS:
        ds[v].values[:] = getattr(merged, v)
    ds.attrs["shard"] = f"merged {n}"
    ds.attrs["wall_time_s"] = float(sum(float(p.attrs["wall_time_s"]) for p in parts))
    ds.attrs["wall_time_note"] = f"sum over {n} shard jobs"
    return ds


def merge_shards(shard_paths, out_path, logger) -> None:
    from vbi.io import read_dataset, write_dataset

    ds = merge([read_dataset(p) for p in shard_paths])
    write_dataset(ds, out_path)
    logger.info("merged %d shards -> %s", len(shard_paths), out_path)


def _snakemake_main(smk) -> None:
    logger = setup_logging(smk.log[0] if smk.log else None, "hsm")
    if smk.params.mode == "merge":
        run_logged(logger, merge_shards, list(smk.input), smk.output[0], logger)
    else:
        run_logged(logger, run_shard, dict(smk.params.case), smk.params.case_id,
                   list(smk.params.shard), smk.output[0], logger)


def _cli(argv) -> None:
    logger = setup_logging(None, "hsm")
    if argv[0] == "merge":
        merge_shards(argv[2:], argv[1], logger)
        return
    from vbi.config import iter_cases, load_config

    _, config, case_id, out, *shard = argv
    case = next(workflow_case(c) for _, cid, c in iter_cases(load_config(config))
                if cid == case_id)
    run_shard(case, case_id, [int(x) for x in shard] or [0, 1], out, logger)


if "snakemake" in globals():
    _snakemake_main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    _cli(sys.argv[1:])
