# Overlay: a larger HSM for the eight Chapter 5 table cases (Tables 5.3-5.10, the two-axle
# coupled model): 24 outer interval samples (the 8 vertices + 16 interior) x 2,000 inner Monte
# Carlo samples, instead of config/config.yaml's 8 x 200. This is not the thesis's scale: the
# thesis says its HSM was run "similarly as last chapter", i.e. 10,000 x 10,000, which is
# what the single-point twins get here (instead of 10,000 x 2,000; by superposition, one FE
# run per inner sample).
#
#   snakemake -j2 chapter5 --configfile config/config.yaml config/examples/chapter5_hsm_24x2000.yaml
#
# After a run of the main config only those eight cases' solve jobs and what is built from
# them rerun. On a cluster use the SLURM profile and raise studies.chapter5.shards.
studies:
  chapter5:
    cases:
      table5_3: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_4: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_5: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_6: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_7: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_8: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_9: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_10: {samples: {hsm_outer: 24, hsm_inner: 2000}}
      table5_3_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_4_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_5_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_6_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_7_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_8_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_9_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
      table5_10_single_point: {samples: {hsm_outer: 10000, hsm_inner: 10000}}
