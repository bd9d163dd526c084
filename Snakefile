"""vbi workflow: each thesis chapter is a target (SPEC.md, DESIGN.md "Workflow and data").

    snakemake -j2            # = all
    snakemake -j2 chapter2   # one chapter
    snakemake -j2 chapter2 --configfile config/quick.yaml   # small, for tests and CI

The config is validated before any rule is defined, so an invalid config stops with one line
("<key>: <rule>") and no job runs. Rules live in workflow/rules/, scripts in workflow/scripts/.
"""

import sys

from snakemake.utils import min_version, validate

from vbi.config import ConfigError, validate_config

min_version("9.0")


configfile: "config/config.yaml"


# 1. vbi's validation: the same JSON schema plus the cross-field rules (x < L, random names,
#    methods vs uncertain parameters ...), every failure one line "key: rule".
try:
    VALID_CONFIG = validate_config(config)
except ConfigError as err:
    sys.exit(f"vbi: invalid config: {err}")
# 2. Snakemake's own schema check (same file; cannot fail once 1 passed, kept as the contract).
try:
    validate(config, "workflow/schemas/config.schema.yaml")
except Exception as err:  # WorkflowError with a multi-line jsonschema report: keep one line
    first = next((ln for ln in str(err).splitlines() if ln.strip()), str(err))
    sys.exit(f"vbi: invalid config: {first.strip()}")


include: "workflow/rules/common.smk"
include: "workflow/rules/chapter2.smk"
include: "workflow/rules/chapter3.smk"
include: "workflow/rules/chapter4.smk"
include: "workflow/rules/chapter5.smk"


rule all:
    """Every chapter (Chapters 2-5)."""
    default_target: True
    input:
        rules.chapter2.input,
        rules.chapter3.input,
        rules.chapter4.input,
        rules.chapter5.input,
