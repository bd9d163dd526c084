# Overlay: Chapter 5's HSM at the thesis's scale for the eight table cases (Tables 5.3-5.10:
# 208 outer interval samples = the 8 vertices + 200 interior, x 2,000 inner Monte Carlo samples
# of the coupled FE model), instead of config/config.yaml's 24 x 2,000. Use it on top of the
# main config (Snakemake merges later config files into earlier ones, key by key):
#
#   snakemake -j2 chapter5 --configfile config/config.yaml config/chapter5_thesis_hsm.yaml
#
# Cost here: ~8 min per table case on one core (416,000 coupled FE runs of ~1.15 ms), about
# 35 min for the eight on 2 cores. After a run of the main config, only those eight cases'
# jobs (solver, HSM shards and merge) and what is built from their files rerun. On SLURM use
# the slurm profile and raise chapters.chapter5.shards in the main config before the first run
# (changing it later reruns every Chapter 5 HSM).
chapters:
  chapter5:
    cases:
      table5_3: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_4: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_5: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_6: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_7: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_8: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_9: {samples: {hsm_outer: 208, hsm_inner: 2000}}
      table5_10: {samples: {hsm_outer: 208, hsm_inner: 2000}}
