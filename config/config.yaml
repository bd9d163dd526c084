# vbi workflow configuration: the thesis's Chapters 2-5 as four studies, at full size.
#
# Validated (workflow/schemas/config.schema.yaml, plus vbi's cross-field rules) before any job
# runs. A study holds `defaults` (case keys every case shares; a case's own keys win, the
# mappings vehicle/bridge/samples/newmark/response merge key by key), `cases` (id = the thesis
# table or figure it makes), an optional `sweep` (a grid of case keys; members get ids
# <case>_<key><value>), `products` (tables and figures, vbi.products kinds) and `checks` + an
# `errata` template (ERRATA.md, every verdict computed from the checks). Each job receives
# only its own cases, so editing one case reruns that case and what is built from it;
# editing a label or a product's title re-renders only.
#
# Sizes for tests: `--configfile config/config.yaml config/quick.yaml` (an overlay).
# Units: SI; rho is the mass per unit length (kg/m); deflection positive downward.
seed: 20140101
# results/SUMMARY.md (and the README's results summary): rendered from every study's checks
summary: config/summary.md
studies:
  chapter2:
    description: >-
      Probabilistic dynamic analysis of VBI (thesis Chapter 2): moving sprung mass
      (Table 2.1) and quarter car (Tables 2.2/2.3) on a simply supported beam,
      RVFMM (first and second order) validated by MCSM, smooth and rough road.
    defaults:
      # Example 2 (Section 2.5.2): quarter car of Tables 2.2/2.3. k_s = 1.8e5 N/m: Table 2.3
      # prints 1.8 x 10^(7/2).
      vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0,
                k_t: 7.2e7, c_t: 960.0}
      bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
      road: null
      speed: 5.0
      x: 20.0
      solver: decoupled
      dt: 0.001
      methods: [deterministic, rvfmm, rvfmm2, mcsm]
      samples: {mc: 10000}
      sampler: mc
    cases:
      # -- Example 1 (Section 2.5.1): moving sprung mass, Table 2.1. zeta = 0: Section
      #    2.3.1 says bridge damping is not considered.
      fig2_3: {label: "Sprung mass, v = 5 m/s", thesis: {figures: "2.3", parameters: "Table 2.1"},
               vehicle: &sprung {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5},
               bridge: &bridge21 {E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0},
               methods: [deterministic]}
      fig2_4: {label: "Sprung mass, v = 10 m/s", thesis: {figures: "2.4", parameters: "Table 2.1"},
               vehicle: *sprung, bridge: *bridge21, speed: 10.0, methods: [deterministic]}
      fig2_5: {label: "Sprung mass, v = 10 m/s, COV(m_v) = 0.1",
               thesis: {figures: "2.5", parameters: "Table 2.1"}, vehicle: *sprung,
               bridge: *bridge21, speed: 10.0, random: {m_v: {cov: 0.1}}}
      fig2_6: {label: "Sprung mass, v = 10 m/s, COV(rho) = 0.1",
               thesis: {figures: "2.6", parameters: "Table 2.1"}, vehicle: *sprung,
               bridge: *bridge21, speed: 10.0, random: {rho: {cov: 0.1}}}
      fig2_7: {label: "Sprung mass, v = 10 m/s, COV(E) = 0.1",
               thesis: {figures: "2.7", parameters: "Table 2.1"}, vehicle: *sprung,
               bridge: *bridge21, speed: 10.0, random: {E: {cov: 0.1}}}
      fig2_8: {label: "Sprung mass, v = 10 m/s, COV(I) = 0.1",
               thesis: {figures: "2.8", parameters: "Table 2.1"}, vehicle: *sprung,
               bridge: *bridge21, speed: 10.0, random: {I: {cov: 0.1}}}
      fig2_9: {label: "Sprung mass, v = 10 m/s, COV(all) = 0.1",
               thesis: {figures: "2.9", parameters: "Table 2.1"}, vehicle: *sprung,
               bridge: *bridge21, speed: 10.0,
               random: {m_v: {cov: 0.1}, rho: {cov: 0.1}, E: {cov: 0.1}, I: {cov: 0.1}}}
      # -- Example 2 (Section 2.5.2.1): quarter car, smooth road.
      fig2_10: {label: "Quarter car, v = 5 m/s",
                thesis: {figures: "2.10", parameters: "Tables 2.2, 2.3"}, methods: [deterministic]}
      fig2_11: {label: "Quarter car, v = 20 m/s",
                thesis: {figures: "2.11", parameters: "Tables 2.2, 2.3"}, speed: 20.0,
                methods: [deterministic]}
      #    Tables 2.4-2.10 (v = 5 m/s). 'm1'/'m2' of Tables 2.4/2.5 read as m_u/m_s (ERRATA).
      table2_4: {label: "Quarter car, v = 5 m/s, COV(m_u) = 0.05",
                 thesis: {table: "2.4", figures: "2.12(b)", parameters: "Tables 2.2, 2.3"},
                 random: {m_u: {cov: 0.05}}}
      table2_5: {label: "Quarter car, v = 5 m/s, COV(m_s) = 0.05",
                 thesis: {table: "2.5", figures: "2.12(a)", parameters: "Tables 2.2, 2.3"},
                 random: {m_s: {cov: 0.05}}}
      table2_6: {label: "Quarter car, v = 5 m/s, COV(E) = 0.05",
                 thesis: {table: "2.6", figures: "2.12(d)", parameters: "Tables 2.2, 2.3"},
                 random: {E: {cov: 0.05}}}
      table2_7: {label: "Quarter car, v = 5 m/s, COV(rho) = 0.05",
                 thesis: {table: "2.7", figures: "2.12(c)", parameters: "Tables 2.2, 2.3"},
                 random: {rho: {cov: 0.05}}}
      table2_8: {label: "Quarter car, v = 5 m/s, COV(I) = 0.05",
                 thesis: {table: "2.8", figures: "2.12(e)", parameters: "Tables 2.2, 2.3"},
                 random: {I: {cov: 0.05}}}
      table2_9: {label: "Quarter car, v = 5 m/s, COV(all) = 0.05",
                 thesis: {table: "2.9", figures: "2.12(f)", parameters: "Tables 2.2, 2.3"},
                 random: &all05 {m_s: {cov: 0.05}, m_u: {cov: 0.05}, rho: {cov: 0.05},
                                 E: {cov: 0.05}, I: {cov: 0.05}}}
      table2_10: {label: "Quarter car, v = 5 m/s, COV(all) = 0.1",
                  thesis: {table: "2.10", figures: "2.13, 2.14", parameters: "Tables 2.2, 2.3"},
                  random: {m_s: {cov: 0.1}, m_u: {cov: 0.1}, rho: {cov: 0.1}, E: {cov: 0.1},
                           I: {cov: 0.1}}}
      # -- Rough road (Section 2.5.2.2, Eq 2.2 with A_r = 2e-6 m^3, 200 harmonics).
      fig2_15: {label: "Quarter car, rough road, v = 5 m/s",
                thesis: {figures: "2.15", parameters: "Tables 2.2, 2.3"},
                road: &rough {A_r: 2.0e-6, n_harmonics: 200}, methods: [deterministic]}
      fig2_16_smooth: {label: "Quarter car, smooth road, v = 5 m/s, COV = 0.05",
                       thesis: {figures: "2.16, 2.18", parameters: "Tables 2.2, 2.3"},
                       random: &road05 {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05},
                                        m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05},
                                        c_t: {cov: 0.05}}}
      fig2_16_rough: {label: "Quarter car, rough road, v = 5 m/s, COV = 0.05",
                      thesis: {figures: "2.16, 2.18", parameters: "Tables 2.2, 2.3"},
                      road: *rough, random: *road05}
      fig2_17_smooth: {label: "Quarter car, smooth road, v = 20 m/s, COV = 0.05",
                       thesis: {figures: "2.17", parameters: "Tables 2.2, 2.3"}, speed: 20.0,
                       random: *road05}
      fig2_17_rough: {label: "Quarter car, rough road, v = 20 m/s, COV = 0.05",
                      thesis: {figures: "2.17", parameters: "Tables 2.2, 2.3"}, speed: 20.0,
                      road: *rough, random: *road05}
    products:
      fig_2_3: &histories
        kind: histories
        title: "Fig 2.3: midspan deflection, moving sprung mass, v = 5 m/s"
        note: &decoupled_note >-
          Ours: the decoupled modal solution (the thesis's model, Eqs 2.26-2.29) and the fully
          coupled vehicle-bridge solution of the same case.
        cases: [fig2_3]
        lines: [deterministic_decoupled, deterministic_coupled]
        marker: peak
      fig_2_4: {<<: *histories, title: "Fig 2.4: midspan deflection, moving sprung mass, v = 10 m/s",
                cases: [fig2_4]}
      fig_2_10: {<<: *histories, title: "Fig 2.10: midspan deflection, quarter car, v = 5 m/s",
                 cases: [fig2_10]}
      fig_2_11: {<<: *histories, title: "Fig 2.11: midspan deflection, quarter car, v = 20 m/s",
                 cases: [fig2_11]}
      fig_2_5: &std
        kind: histories
        title: "Fig 2.5: std of the midspan deflection, sprung mass, v = 10 m/s, COV(m_v) = 0.1"
        note: &random_note >-
          Ours: RVFMM first and second order (perturbation of the decoupled modal solution)
          and MCSM with its +-2 standard-error band.
        cases: [fig2_5]
        var: std
        lines: [mcsm, rvfmm, rvfmm2]
      fig_2_6: {<<: *std, cases: [fig2_6],
                title: "Fig 2.6: std of the midspan deflection, sprung mass, v = 10 m/s, COV(rho) = 0.1"}
      fig_2_7: {<<: *std, cases: [fig2_7],
                title: "Fig 2.7: std of the midspan deflection, sprung mass, v = 10 m/s, COV(E) = 0.1"}
      fig_2_8: {<<: *std, cases: [fig2_8],
                title: "Fig 2.8: std of the midspan deflection, sprung mass, v = 10 m/s, COV(I) = 0.1"}
      fig_2_9: {<<: *std, cases: [fig2_9],
                title: "Fig 2.9: std of the midspan deflection, sprung mass, v = 10 m/s, COV(m_v, rho, E, I) = 0.1"}
      fig_2_12:
        <<: *std
        title: "Fig 2.12: std of the midspan deflection, quarter car, v = 5 m/s"
        cases: [table2_5, table2_4, table2_7, table2_6, table2_8, table2_9]
        panels: ["(a) COV of sprung mass m_s = 0.05", "(b) COV of unsprung mass m_u = 0.05",
                 "(c) COV of mass per unit length rho = 0.05", "(d) COV of Young's modulus E = 0.05",
                 "(e) COV of moment of inertia I = 0.05", "(f) COV of all (m_s, m_u, rho, E, I) = 0.05"]
      fig_2_13: {<<: *std, cases: [table2_10],
                 title: "Fig 2.13: std of the midspan deflection, quarter car, v = 5 m/s, COV(all) = 0.1"}
      fig_2_14: {<<: *std, cases: [table2_10], var: mean,
                 title: "Fig 2.14: mean midspan deflection, quarter car, v = 5 m/s, COV(all) = 0.1"}
      fig_2_15:
        kind: histories
        title: "Fig 2.15: interaction force, quarter car on a rough road, v = 5 m/s"
        note: >-
          The decoupled model's force on the deck, Eq 2.32 ((m_s + m_u) g + k_t r + c_t dr/dt),
          against the tyre force of the fully coupled solution on the same road.
        cases: [fig2_15]
        var: contact_force
        lines: [deterministic_decoupled, deterministic_coupled]
      fig_2_16: &roads
        kind: histories
        title: "Fig 2.16: mean midspan deflection, smooth vs rough road, v = 5 m/s"
        note: *random_note
        cases: [fig2_16_smooth, fig2_16_rough]
        overlay: true
        var: mean
        lines: [rvfmm, mcsm]
      fig_2_17: {<<: *roads, cases: [fig2_17_smooth, fig2_17_rough],
                 title: "Fig 2.17: mean midspan deflection, smooth vs rough road, v = 20 m/s"}
      fig_2_18: {<<: *roads, var: std,
                 title: "Fig 2.18: std of the midspan deflection, smooth vs rough road, v = 5 m/s"}
      table_2_4: &table2
        kind: values_at_times
        title: "Table 2.4: std of the midspan deflection, thesis caption COV(m1) = 0.05 (read as COV(m_u) = 0.05)"
        note: >-
          Ours (RVFMM, RVFMM2, MCSM) at the thesis's times beside its RVFMM and MCSM; 'm1' of
          the caption is read as the unsprung mass m_u (the small std).
        cases: [table2_4]
        outputs: [rvfmm, rvfmm2, mcsm]
        variables: [std]
        times: [1.6, 2.8, 3.6, 4.4]
        reference: mcsm
        thesis: {table: "2.4", methods: {rvfmm: RVFMM, mcsm: MCSM}}
        wall_time: true
      table_2_5: {<<: *table2, cases: [table2_5], thesis: {table: "2.5", methods: {rvfmm: RVFMM, mcsm: MCSM}},
                  title: "Table 2.5: std of the midspan deflection, thesis caption COV(m2) = 0.05 (read as COV(m_s) = 0.05)",
                  note: "Ours beside the thesis's RVFMM and MCSM; 'm2' read as the sprung mass m_s."}
      table_2_6: {<<: *table2, cases: [table2_6], thesis: {table: "2.6", methods: {rvfmm: RVFMM, mcsm: MCSM}},
                  title: "Table 2.6: std of the midspan deflection, COV(E) = 0.05", note: "Ours beside the thesis's RVFMM and MCSM."}
      table_2_7: {<<: *table2, cases: [table2_7], thesis: {table: "2.7", methods: {rvfmm: RVFMM, mcsm: MCSM}},
                  title: "Table 2.7: std of the midspan deflection, COV(rho) = 0.05", note: "Ours beside the thesis's RVFMM and MCSM."}
      table_2_8: {<<: *table2, cases: [table2_8], thesis: {table: "2.8", methods: {rvfmm: RVFMM, mcsm: MCSM}},
                  title: "Table 2.8: std of the midspan deflection, COV(I) = 0.05", note: "Ours beside the thesis's RVFMM and MCSM."}
      table_2_9: {<<: *table2, cases: [table2_9], thesis: {table: "2.9", methods: {rvfmm: RVFMM, mcsm: MCSM}},
                  title: "Table 2.9: std of the midspan deflection, COV(all) = 0.05", note: "Ours beside the thesis's RVFMM and MCSM."}
      table_2_10: {<<: *table2, cases: [table2_10], thesis: {table: "2.10", methods: {rvfmm: RVFMM, mcsm: MCSM}},
                   title: "Table 2.10: std of the midspan deflection, COV(all) = 0.1", note: "Ours beside the thesis's RVFMM and MCSM."}
      coupled_vs_decoupled:
        kind: solver_comparison
        title: "Decoupled (the thesis's model) vs fully coupled VBI: peak midspan deflection and its time, every Chapter 2 case"
        note: Ours, beyond the thesis (no thesis table).
        cases: [fig2_3, fig2_4, fig2_5, fig2_6, fig2_7, fig2_8, fig2_9, fig2_10, fig2_11,
                table2_4, table2_5, table2_6, table2_7, table2_8, table2_9, table2_10, fig2_15,
                fig2_16_smooth, fig2_16_rough, fig2_17_smooth, fig2_17_rough]
        outputs: [deterministic_decoupled, deterministic_coupled]
    errata: config/errata/chapter2.md
    checks:
      # -- Tables 2.4-2.10: our RVFMM (first, second order) against our MCSM, per table
      rv_vs_mc: {kind: stats, of: {product: &t2 [table_2_4, table_2_5, table_2_6, table_2_7, table_2_8, table_2_9, table_2_10], column: vs_reference_pct, where: {variable: std, output: rvfmm}}, key: time_s, per: product}
      rv_std: {kind: stats, of: {product: *t2, column: value, where: {variable: std, output: rvfmm}}, key: time_s, per: product}
      rv2_vs_mc: {kind: stats, of: {product: *t2, column: vs_reference_pct, where: {variable: std, output: rvfmm2}}, per: product}
      rv2_over_rv:
        kind: ratio
        a: {product: *t2, column: value, where: {variable: std, output: rvfmm2}}
        b: {product: *t2, column: value, where: {variable: std, output: rvfmm}}
        per: product
      rv_z:  # (RVFMM - MCSM) in MCSM standard errors
        kind: formula
        vars:
          rv: {product: *t2, column: value, where: {variable: std, output: rvfmm}}
          mc: {product: *t2, column: value, where: {variable: std, output: mcsm}}
          se: {product: *t2, column: reference_se, where: {variable: std, output: mcsm}}
        expr: (rv - mc) / se
        per: product
      n_mc: {kind: value, of: {case: table2_4, key: samples.mc}}
      thesis_rv_vs_mc: {kind: stats, of: {product: *t2, column: thesis_difference_pct, where: {variable: std, output: rvfmm}}}
      thesis_over_ours: {kind: stats, of: {product: *t2, column: thesis_over_ours, where: {variable: std, output: rvfmm}}, per: product}
      # -- Table 2.5's RVFMM and MCSM rows
      t25_rv_over_mc: {kind: ratio, a: {thesis: "2.5", quantity: std, method: RVFMM}, b: {thesis: "2.5", quantity: std, method: MCSM}}
      t25_diff: {kind: stats, of: {thesis: "2.5", quantity: difference_percent}}
      # -- t = 1.6 s of Tables 2.6 (E) and 2.8 (I)
      at16_th_rv: {kind: stats, of: {product: &t68 [table_2_6, table_2_8], column: thesis_value, where: {time_s: 1.6, output: rvfmm}}, per: product}
      at16_th_mc: {kind: stats, of: {product: *t68, column: thesis_value, where: {time_s: 1.6, output: mcsm}}, per: product}
      at16_th_diff: {kind: stats, of: {product: *t68, column: thesis_difference_pct, where: {time_s: 1.6, output: rvfmm}}, per: product}
      at16_ours: {kind: stats, of: {product: *t68, column: value, where: {time_s: 1.6, output: rvfmm}}, per: product}
      # -- masses: std from COV(m_s) over std from COV(m_u) = m_s / m_u
      ms_over_mu: {kind: formula, vars: {m_s: {case: table2_5, key: vehicle.m_s}, m_u: {case: table2_4, key: vehicle.m_u}}, expr: m_s / m_u}
      masses_ours: {kind: ratio, a: {product: table_2_5, column: value, where: {variable: std, output: rvfmm}}, b: {product: table_2_4, column: value, where: {variable: std, output: rvfmm}}}
      masses_thesis_rv: {kind: ratio, a: {thesis: "2.5", quantity: std, method: RVFMM}, b: {thesis: "2.4", quantity: std, method: RVFMM}}
      masses_thesis_mc: {kind: ratio, a: {thesis: "2.5", quantity: std, method: MCSM}, b: {thesis: "2.4", quantity: std, method: MCSM}}
      # -- COV scaling: Table 2.10 over Table 2.9
      cov_factor: {kind: formula, vars: {a: {case: table2_10, key: random.E.cov}, b: {case: table2_9, key: random.E.cov}}, expr: a / b}
      cov_ours_rv: {kind: ratio, a: {product: table_2_10, column: value, where: {variable: std, output: rvfmm}}, b: {product: table_2_9, column: value, where: {variable: std, output: rvfmm}}}
      cov_ours_mc: {kind: ratio, a: {product: table_2_10, column: value, where: {variable: std, output: mcsm}}, b: {product: table_2_9, column: value, where: {variable: std, output: mcsm}}}
      cov_thesis_rv: {kind: ratio, a: {thesis: "2.10", quantity: std, method: RVFMM}, b: {thesis: "2.9", quantity: std, method: RVFMM}}
      # -- sum of variances: sqrt(sum of Tables 2.4-2.8 squared) / Table 2.9
      rss_ours:
        kind: rss
        parts: [{product: table_2_4, column: value, where: {variable: std, output: rvfmm}},
                {product: table_2_5, column: value, where: {variable: std, output: rvfmm}},
                {product: table_2_6, column: value, where: {variable: std, output: rvfmm}},
                {product: table_2_7, column: value, where: {variable: std, output: rvfmm}},
                {product: table_2_8, column: value, where: {variable: std, output: rvfmm}}]
        total: {product: table_2_9, column: value, where: {variable: std, output: rvfmm}}
        key: time_s
      rss_thesis:
        kind: rss
        parts: [{thesis: "2.4", quantity: std, method: MCSM}, {thesis: "2.5", quantity: std, method: MCSM},
                {thesis: "2.6", quantity: std, method: MCSM}, {thesis: "2.7", quantity: std, method: MCSM},
                {thesis: "2.8", quantity: std, method: MCSM}]
        total: {thesis: "2.9", quantity: std, method: MCSM}
        key: time_s
      # -- E and I (Tables 2.6 and 2.8)
      e_vs_i_ours: {kind: ratio, a: {product: table_2_6, column: value, where: {variable: std}}, b: {product: table_2_8, column: value, where: {variable: std}}}
      e_vs_i_thesis: {kind: ratio, a: {thesis: "2.6", quantity: std, method: RVFMM}, b: {thesis: "2.8", quantity: std, method: RVFMM}, key: time_s}
      e_thesis: {kind: stats, of: {thesis: "2.6", quantity: std, method: RVFMM}}
      i_thesis: {kind: stats, of: {thesis: "2.8", quantity: std, method: RVFMM}}
      # -- wall times
      wall_rv: {kind: stats, of: {product: *t2, column: value, where: {variable: wall_time, output: rvfmm}}, per: product}
      wall_mc: {kind: stats, of: {product: *t2, column: value, where: {variable: wall_time, output: mcsm}}, per: product}
      wall_th_rv: {kind: stats, of: {product: *t2, column: thesis_value, where: {variable: wall_time, output: rvfmm}}, per: product}
      wall_th_mc: {kind: stats, of: {product: *t2, column: thesis_value, where: {variable: wall_time, output: mcsm}}, per: product}
      speedup_ours:
        kind: ratio
        a: {product: *t2, column: value, where: {variable: wall_time, output: mcsm}}
        b: {product: *t2, column: value, where: {variable: wall_time, output: rvfmm}}
      speedup_thesis:
        kind: ratio
        a: {product: *t2, column: thesis_value, where: {variable: wall_time, output: mcsm}}
        b: {product: *t2, column: thesis_value, where: {variable: wall_time, output: rvfmm}}
      # -- readings (the case data the text quotes)
      k_s: {kind: value, of: {case: table2_4, key: vehicle.k_s}}
      zeta_ex1: {kind: value, of: {case: fig2_3, key: bridge.zeta}}
      zeta_ex2: {kind: value, of: {case: table2_4, key: bridge.zeta}}
      n_modes: {kind: value, of: {case: table2_4, key: bridge.n_modes}}
      A_r: {kind: value, of: {case: fig2_15, key: road.A_r}}
      n_harmonics: {kind: value, of: {case: fig2_15, key: road.n_harmonics}}
      v_fig2_16: {kind: value, of: {case: fig2_16_smooth, key: speed}}
      v_fig2_17: {kind: value, of: {case: fig2_17_smooth, key: speed}}
      cov_roads: {kind: value, of: {case: fig2_16_rough, key: random.k_t.cov}}
      # -- the decoupled approximation: fully coupled vs decoupled peaks
      smooth_peak_diff:
        kind: stats
        of: {product: coupled_vs_decoupled, column: peak_vs_first_pct,
             where: {output: deterministic_coupled,
                     case: [fig2_3, fig2_4, fig2_5, fig2_6, fig2_7, fig2_8, fig2_9, fig2_10, fig2_11,
                            table2_4, table2_5, table2_6, table2_7, table2_8, table2_9, table2_10,
                            fig2_16_smooth, fig2_17_smooth]}}
        key: case
      vehicle_over_span_ex1: {kind: formula, vars: {m_v: {case: fig2_3, key: vehicle.m_v}, rho: {case: fig2_3, key: bridge.rho}, L: {case: fig2_3, key: bridge.L}}, expr: m_v / (rho * L)}
      vehicle_over_span_ex2: {kind: formula, vars: {m_s: {case: table2_4, key: vehicle.m_s}, m_u: {case: table2_4, key: vehicle.m_u}, rho: {case: table2_4, key: bridge.rho}, L: {case: table2_4, key: bridge.L}}, expr: (m_s + m_u) / (rho * L)}
      # -- rough road (Figs 2.15-2.18): Eq 2.32's force, peaks decoupled and coupled
      k_t: {kind: value, of: {case: fig2_15, key: vehicle.k_t}}
      weight: {kind: formula, vars: {m_s: {case: fig2_15, key: vehicle.m_s}, m_u: {case: fig2_15, key: vehicle.m_u}}, expr: (m_s + m_u) * g}
      longest_wave: {kind: formula, vars: {L: {case: fig2_15, key: bridge.L}}, expr: 2 * L}
      longest_amplitude:  # Eq 2.2: sqrt(4 A_r (w_s / w_so)^-2), w_s = 2 pi / L_c, L_c = 2 L, w_so = 1 / (2 pi)
        kind: formula
        vars: {A_r: {case: fig2_15, key: road.A_r}, L: {case: fig2_15, key: bridge.L}}
        expr: sqrt(4 * A_r * ((2 * pi / (2 * L)) / (1 / (2 * pi))) ** -2)
      force_decoupled_slow: {kind: stats, of: {case: fig2_16_rough, output: deterministic_decoupled, var: contact_force}}
      force_decoupled_fast: {kind: stats, of: {case: fig2_17_rough, output: deterministic_decoupled, var: contact_force}}
      force_coupled_slow: {kind: stats, of: {case: fig2_16_rough, output: deterministic_coupled, var: contact_force}}
      force_coupled_fast: {kind: stats, of: {case: fig2_17_rough, output: deterministic_coupled, var: contact_force}}
      v_slow: {kind: value, of: {case: fig2_16_rough, key: speed}}
      v_fast: {kind: value, of: {case: fig2_17_rough, key: speed}}
      peak_decoupled: {kind: stats, of: {product: coupled_vs_decoupled, column: peak, where: {output: deterministic_decoupled}}, per: case}
      peak_coupled: {kind: stats, of: {product: coupled_vs_decoupled, column: peak, where: {output: deterministic_coupled}}, per: case}
  chapter3:
    description: >-
      Interval dynamic analysis of VBI (thesis Chapter 3): half car of Table 3.2 on the
      40 m beam at v = 10 m/s; m1, m2, m_v, rho, E, I interval (alone and all six),
      IAM and the vertex method vs LHNPSO (50 particles x 200 iterations) and uniform MC.
    defaults:
      # Table 3.2 data; zeta = 0.05: Chapter 3 gives no damping ratio, Chapters 4-5 use 0.05.
      # ICR = half-width / midpoint (Eq 3.1d). Main cases: contact single_point (the whole
      # weight at x = v t, the thesis's Eq 3.13 reading); '_axles' cases: each axle's own
      # load (shown beside them in the tables).
      vehicle: &halfcar {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0,
                         m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6,
                         k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0,
                         a1: 0.52, a2: 0.48, S: 4.27}
      bridge: &bridge32 {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
      road: null
      speed: 10.0
      x: 20.0
      solver: decoupled
      dt: 0.001
      methods: [iam, vertex, lhnpso]
      samples: {pso_particles: 50, pso_iterations: 200, mc: 10000}
      # The thesis does not state the evaluation time of Tables 3.3-3.10; every table shows
      # two readings: the peak of the nominal response, and the first time it reaches the
      # thesis's printed midpoint 6.03800e-3 m.
      times: [peak, {reaching: 6.03800e-3}]
    # every case at the thesis's six interval change ratios (ids <case>_icr<value>)
    sweep: {interval.*.icr: [0.01, 0.02, 0.04, 0.05, 0.08, 0.1]}
    cases:
      table3_4: {label: "ICR(m1) = {icr}, single-point load", interval: {m1: {icr: 0.1}},
                 thesis: {table: "3.4", figures: "3.4(a), 3.6, 3.13(a)", parameters: "Table 3.2"}}
      table3_5: {label: "ICR(m2) = {icr}, single-point load", interval: {m2: {icr: 0.1}},
                 thesis: {table: "3.5", figures: "3.4(a), 3.7, 3.13(b)", parameters: "Table 3.2"}}
      table3_6: {label: "ICR(m_v) = {icr}, single-point load", interval: {m_v: {icr: 0.1}},
                 thesis: {table: "3.6", figures: "3.4(a), 3.8, 3.13(c)", parameters: "Table 3.2"}}
      table3_7: {label: "ICR(rho) = {icr}, single-point load", interval: {rho: {icr: 0.1}},
                 thesis: {table: "3.7", figures: "3.4(b), 3.9, 3.13(d)", parameters: "Table 3.2"}}
      table3_8: {label: "ICR(E) = {icr}, single-point load", interval: {E: {icr: 0.1}},
                 methods: [iam, vertex, lhnpso, mcsm_interval],
                 thesis: {table: "3.8, 3.3", figures: "3.4(b), 3.10, 3.13(e)", parameters: "Table 3.2"}}
      table3_9: {label: "ICR(I) = {icr}, single-point load", interval: {I: {icr: 0.1}},
                 thesis: {table: "3.9", figures: "3.4(b), 3.11, 3.13(f)", parameters: "Table 3.2"}}
      table3_10: {label: "ICR(m1, m2, m_v, rho, E, I) = {icr}, single-point load",
                  interval: &all6 {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1},
                                   rho: {icr: 0.1}, E: {icr: 0.1}, I: {icr: 0.1}},
                  methods: [iam, vertex, lhnpso, mcsm_interval],
                  thesis: {table: "3.10", figures: "3.5, 3.12, 3.13(g)", parameters: "Table 3.2"}}
      table3_4_axles: {label: "ICR(m1) = {icr}, axle loads", interval: {m1: {icr: 0.1}},
                       vehicle: {contact: axles}}
      table3_5_axles: {label: "ICR(m2) = {icr}, axle loads", interval: {m2: {icr: 0.1}},
                       vehicle: {contact: axles}}
      table3_6_axles: {label: "ICR(m_v) = {icr}, axle loads", interval: {m_v: {icr: 0.1}},
                       vehicle: {contact: axles}}
      table3_7_axles: {label: "ICR(rho) = {icr}, axle loads", interval: {rho: {icr: 0.1}},
                       vehicle: {contact: axles}}
      table3_8_axles: {label: "ICR(E) = {icr}, axle loads", interval: {E: {icr: 0.1}},
                       vehicle: {contact: axles}, methods: [iam, vertex, lhnpso, mcsm_interval]}
      table3_9_axles: {label: "ICR(I) = {icr}, axle loads", interval: {I: {icr: 0.1}},
                       vehicle: {contact: axles}}
      table3_10_axles: {label: "ICR(all six) = {icr}, axle loads", interval: *all6,
                        vehicle: {contact: axles}, methods: [iam, vertex, lhnpso, mcsm_interval]}
    products:
      table_3_3:
        kind: values_at_times
        title: "Table 3.3: bounds of the midspan deflection by LHNPSO and MCSM, interval E alone"
        note: &ch3_note >-
          Ours: IAM (Eqs 3.5-3.6, first order), the vertex method, LHNPSO and uniform interval
          MC on the decoupled modal solution, at both evaluation readings (nominal peak;
          nominal = the thesis's midpoint 6.038 mm), beside the thesis's values.
        cases: [table3_8_icr0.05, table3_8_icr0.08, table3_8_icr0.1, table3_8_axles_icr0.05,
                table3_8_axles_icr0.08, table3_8_axles_icr0.1]
        outputs: [lhnpso, mcsm_interval, vertex]
        variables: [lower, upper]
        times: [peak, reaching]
        thesis: {table: "3.3", methods: {lhnpso: LHNPSO, mcsm_interval: MCSM}}
      table_3_4: &ivtable
        kind: values_at_times
        title: "Table 3.4: bounds of the midspan deflection, interval m1 (front suspension mass) alone"
        note: *ch3_note
        cases: [table3_4, table3_4_axles]
        outputs: [iam, vertex, lhnpso]
        variables: [lower, upper]
        times: [peak, reaching]
        thesis: {table: "3.4", methods: {iam: IAM, lhnpso: LHNPSO}}
      table_3_5: {<<: *ivtable, cases: [table3_5, table3_5_axles],
                  thesis: {table: "3.5", methods: {iam: IAM, lhnpso: LHNPSO}},
                  title: "Table 3.5: bounds of the midspan deflection, interval m2 (rear suspension mass) alone"}
      table_3_6: {<<: *ivtable, cases: [table3_6, table3_6_axles],
                  thesis: {table: "3.6", methods: {iam: IAM, lhnpso: LHNPSO}},
                  title: "Table 3.6: bounds of the midspan deflection, interval m_v (sprung mass; printed 'm_w') alone"}
      table_3_7: {<<: *ivtable, cases: [table3_7, table3_7_axles],
                  thesis: {table: "3.7", methods: {iam: IAM, lhnpso: LHNPSO}},
                  title: "Table 3.7: bounds of the midspan deflection, interval rho (mass per unit length) alone"}
      table_3_8: {<<: *ivtable, cases: [table3_8, table3_8_axles],
                  thesis: {table: "3.8", methods: {iam: IAM, lhnpso: LHNPSO}},
                  title: "Table 3.8: bounds of the midspan deflection, interval E (Young's modulus) alone"}
      table_3_9: {<<: *ivtable, cases: [table3_9, table3_9_axles],
                  thesis: {table: "3.9", methods: {iam: IAM, lhnpso: LHNPSO}},
                  title: "Table 3.9: bounds of the midspan deflection, interval I (moment of inertia; printed 'M') alone"}
      table_3_10: {<<: *ivtable, cases: [table3_10, table3_10_axles],
                   thesis: {table: "3.10", methods: {iam: IAM, lhnpso: LHNPSO}},
                   title: "Table 3.10: bounds of the midspan deflection, all six parameters interval"}
      fig_3_3:
        kind: sweep
        title: "Fig 3.3: midpoint of the midspan deflection vs ICR (single-point load, v = 10 m/s), at the nominal peak"
        note: *ch3_note
        cases: [table3_4, table3_5, table3_6, table3_7, table3_8, table3_9]
        y: [{output: iam, var: midpoint, reduce: at, time: peak, label: "IAM midpoint"},
            {output: vertex, var: midpoint, reduce: at, time: peak, label: "vertex midpoint"}]
        xlabel: ICR (half-width / midpoint)
        ylabel: midpoint of the deflection at the nominal peak (mm)
      fig_3_4:
        kind: sweep
        title: "Fig 3.4: interval half-width of the midspan deflection vs ICR, at the nominal peak: (a) vehicle, (b) bridge parameters"
        note: *ch3_note
        cases: [table3_4, table3_5, table3_6, table3_7, table3_8, table3_9]
        y: [{output: iam, var: halfwidth, reduce: at, time: peak, label: "IAM half-width"},
            {output: vertex, var: halfwidth, reduce: at, time: peak, label: "vertex half-width"}]
        xlabel: ICR (half-width / midpoint)
        ylabel: half-width of the deflection at the nominal peak (mm)
      fig_3_5:
        kind: envelopes
        title: "Fig 3.5: IAM vs Monte Carlo, all six parameters interval, ICR 0.1"
        note: *ch3_note
        cases: [table3_10_icr0.1]
        quantity: value
        outputs: [iam, mcsm_interval, vertex]
      fig_3_6: &conv
        kind: convergence
        title: "Fig 3.6: LHNPSO convergence, ICR(m1) = 0.1, single-point load"
        note: *ch3_note
        cases: [table3_4_icr0.1]
        output: lhnpso
        references: [vertex, iam]
      fig_3_7: {<<: *conv, cases: [table3_5_icr0.1], title: "Fig 3.7: LHNPSO convergence, ICR(m2) = 0.1, single-point load"}
      fig_3_8: {<<: *conv, cases: [table3_6_icr0.1], title: "Fig 3.8: LHNPSO convergence, ICR(m_v) = 0.1, single-point load"}
      fig_3_9: {<<: *conv, cases: [table3_7_icr0.1], title: "Fig 3.9: LHNPSO convergence, ICR(rho) = 0.1, single-point load"}
      fig_3_10: {<<: *conv, cases: [table3_8_icr0.1], title: "Fig 3.10: LHNPSO convergence, ICR(E) = 0.1, single-point load"}
      fig_3_11: {<<: *conv, cases: [table3_9_icr0.1], title: "Fig 3.11: LHNPSO convergence, ICR(I) = 0.1, single-point load"}
      fig_3_12: {<<: *conv, cases: [table3_10_icr0.1], title: "Fig 3.12: LHNPSO convergence, all six ICR = 0.1, single-point load"}
      fig_3_13:
        kind: sweep
        title: "Fig 3.13: bounds by IAM and LHNPSO vs ICR (single-point load), at the nominal peak"
        note: *ch3_note
        cases: [table3_4, table3_5, table3_6, table3_7, table3_8, table3_9, table3_10]
        y: [{output: iam, var: lower, reduce: at, time: peak, label: "IAM lower"},
            {output: iam, var: upper, reduce: at, time: peak, label: "IAM upper"},
            {output: lhnpso, var: lower, reduce: at, time: peak, label: "LHNPSO lower"},
            {output: lhnpso, var: upper, reduce: at, time: peak, label: "LHNPSO upper"}]
        xlabel: ICR (half-width / midpoint)
        ylabel: bound of the deflection at the nominal peak (mm)
    errata: config/errata/chapter3.md
    checks:
      # -- the evaluation times (every member of a contact model shares the nominal response)
      th_mid: {kind: stats, of: {thesis: "3.4", method: IAM, where: {param_value: 0.01}}}
      reaching_target: {kind: value, of: {case: table3_4_icr0.01, output: iam, attr: reaching_target}}
      speed: {kind: value, of: {case: table3_4_icr0.01, key: speed}}
      L: {kind: value, of: {case: table3_4_icr0.01, key: bridge.L}}
      x: {kind: value, of: {case: table3_4_icr0.01, key: x}}
      sp_peak_t: {kind: value, of: {case: table3_4_icr0.01, output: iam, attr: peak_time_s}}
      sp_peak_w: {kind: value, of: {case: table3_4_icr0.01, output: iam, attr: peak_value}}
      sp_reach_t: {kind: value, of: {case: table3_4_icr0.01, output: iam, attr: reaching_time_s}}
      sp_reach_cross: {kind: value, of: {case: table3_4_icr0.01, output: iam, attr: reaching_crossing_time_s}}
      sp_reach_w: {kind: value, of: {case: table3_4_icr0.01, output: iam, attr: reaching_value}}
      ax_peak_t: {kind: value, of: {case: table3_4_axles_icr0.01, output: iam, attr: peak_time_s}}
      ax_peak_w: {kind: value, of: {case: table3_4_axles_icr0.01, output: iam, attr: peak_value}}
      ax_reach_t: {kind: value, of: {case: table3_4_axles_icr0.01, output: iam, attr: reaching_time_s}}
      ax_reach_cross: {kind: value, of: {case: table3_4_axles_icr0.01, output: iam, attr: reaching_crossing_time_s}}
      ax_reach_w: {kind: value, of: {case: table3_4_axles_icr0.01, output: iam, attr: reaching_value}}
      static_w:  # P L^3 / (48 E I): the whole weight at midspan
        kind: formula
        vars: {m1: {case: table3_4_icr0.01, key: vehicle.m1}, m2: {case: table3_4_icr0.01, key: vehicle.m2},
               m_v: {case: table3_4_icr0.01, key: vehicle.m_v}, L: {case: table3_4_icr0.01, key: bridge.L},
               E: {case: table3_4_icr0.01, key: bridge.E}, I: {case: table3_4_icr0.01, key: bridge.I}}
        expr: (m1 + m2 + m_v) * g * L**3 / (48 * E * I)
      f1:  # first natural frequency of the simply supported beam, Hz
        kind: formula
        vars: {L: {case: table3_4_icr0.01, key: bridge.L}, E: {case: table3_4_icr0.01, key: bridge.E},
               I: {case: table3_4_icr0.01, key: bridge.I}, rho: {case: table3_4_icr0.01, key: bridge.rho}}
        expr: (pi / L)**2 * sqrt(E * I / rho) / (2 * pi)
      iam_vs_thesis_peak: {kind: stats, of: {product: &t3 [table_3_4, table_3_5, table_3_6, table_3_7, table_3_8, table_3_9, table_3_10], column: vs_thesis_pct, where: {output: iam, time: peak, case: &sp ["table3_?_icr*", "table3_10_icr*"]}}}
      iam_vs_thesis_reaching: {kind: stats, of: {product: *t3, column: vs_thesis_pct, where: {output: iam, time: reaching, case: *sp}}}
      # -- log-sensitivities: the thesis's from its IAM half-widths at ICR 0.01, |dlnW/dlny| = (half-width / midpoint) / ICR
      th_e_m1: &the {kind: formula, expr: abs(hi - lo) / (hi + lo) / icr,
                     vars: {lo: {thesis: "3.4", quantity: lower_bound, method: IAM, where: {param_value: 0.01}},
                            hi: {thesis: "3.4", quantity: upper_bound, method: IAM, where: {param_value: 0.01}},
                            icr: {thesis: "3.4", quantity: lower_bound, method: IAM, where: {param_value: 0.01}, column: param_value}}}
      th_e_m2: {<<: *the, vars: {lo: {thesis: "3.5", quantity: lower_bound, method: IAM, where: {param_value: 0.01}},
                                 hi: {thesis: "3.5", quantity: upper_bound, method: IAM, where: {param_value: 0.01}},
                                 icr: {thesis: "3.5", quantity: lower_bound, method: IAM, where: {param_value: 0.01}, column: param_value}}}
      th_e_m_v: {<<: *the, vars: {lo: {thesis: "3.6", quantity: lower_bound, method: IAM, where: {param_value: 0.01}},
                                  hi: {thesis: "3.6", quantity: upper_bound, method: IAM, where: {param_value: 0.01}},
                                  icr: {thesis: "3.6", quantity: lower_bound, method: IAM, where: {param_value: 0.01}, column: param_value}}}
      th_e_rho: {<<: *the, vars: {lo: {thesis: "3.7", quantity: lower_bound, method: IAM, where: {param_value: 0.01}},
                                  hi: {thesis: "3.7", quantity: upper_bound, method: IAM, where: {param_value: 0.01}},
                                  icr: {thesis: "3.7", quantity: lower_bound, method: IAM, where: {param_value: 0.01}, column: param_value}}}
      th_e_E: {<<: *the, vars: {lo: {thesis: "3.8", quantity: lower_bound, method: IAM, where: {param_value: 0.01}},
                                hi: {thesis: "3.8", quantity: upper_bound, method: IAM, where: {param_value: 0.01}},
                                icr: {thesis: "3.8", quantity: lower_bound, method: IAM, where: {param_value: 0.01}, column: param_value}}}
      # ours the same way from our IAM half-widths (Tables 3.4-3.6, ICR 0.01, the reaching time)
      ours_e_masses_sp: &oem
        kind: formula
        expr: (hi - lo) / (hi + lo) / icr
        per: product
        vars:
          hi: {product: &t3m [table_3_4, table_3_5, table_3_6], column: value, where: {case: &m01 [table3_4_icr0.01, table3_5_icr0.01, table3_6_icr0.01], time: reaching, variable: upper, output: iam}}
          lo: {product: *t3m, column: value, where: {case: *m01, time: reaching, variable: lower, output: iam}}
          icr: {product: *t3m, column: index, where: {case: *m01, time: reaching, variable: lower, output: iam}}
      ours_e_masses_ax:
        <<: *oem
        vars:
          hi: {product: *t3m, column: value, where: {case: &m01a [table3_4_axles_icr0.01, table3_5_axles_icr0.01, table3_6_axles_icr0.01], time: reaching, variable: upper, output: iam}}
          lo: {product: *t3m, column: value, where: {case: *m01a, time: reaching, variable: lower, output: iam}}
          icr: {product: *t3m, column: index, where: {case: *m01a, time: reaching, variable: lower, output: iam}}
      # the exact signed ones of the all-parameter case, (y / W) dW/dy = contribution / (ICR W), at both times
      # (every parameter of this case has the same ICR: the sweep sets interval.*.icr)
      el_sp_peak: &el
        kind: formula
        expr: d / (icr * W)
        key: parameter
        vars:
          d: {case: table3_10_icr0.01, output: iam, var: interval_contribution, at: peak, select: {parameter: [m1, m2, m_v, E, I, rho]}}
          W: {case: table3_10_icr0.01, output: iam, var: midpoint, at: peak}
          icr: {case: table3_10_icr0.01, key: interval.m1.icr}
      el_sp_reaching:
        <<: *el
        vars:
          d: {case: table3_10_icr0.01, output: iam, var: interval_contribution, at: reaching, select: {parameter: [m1, m2, m_v, E, I, rho]}}
          W: {case: table3_10_icr0.01, output: iam, var: midpoint, at: reaching}
          icr: {case: table3_10_icr0.01, key: interval.m1.icr}
      el_ax_peak:
        <<: *el
        vars:
          d: {case: table3_10_axles_icr0.01, output: iam, var: interval_contribution, at: peak, select: {parameter: [m1, m2, m_v, E, I, rho]}}
          W: {case: table3_10_axles_icr0.01, output: iam, var: midpoint, at: peak}
          icr: {case: table3_10_axles_icr0.01, key: interval.m1.icr}
      el_ax_reaching:
        <<: *el
        vars:
          d: {case: table3_10_axles_icr0.01, output: iam, var: interval_contribution, at: reaching, select: {parameter: [m1, m2, m_v, E, I, rho]}}
          W: {case: table3_10_axles_icr0.01, output: iam, var: midpoint, at: reaching}
          icr: {case: table3_10_axles_icr0.01, key: interval.m1.icr}
      share_m1: &share
        kind: formula
        expr: m1 / (m1 + m2 + m_v)
        vars: {m1: {case: table3_4_icr0.01, key: vehicle.m1}, m2: {case: table3_4_icr0.01, key: vehicle.m2},
               m_v: {case: table3_4_icr0.01, key: vehicle.m_v}}
      share_m2: {<<: *share, expr: m2 / (m1 + m2 + m_v)}
      share_m_v: {<<: *share, expr: m_v / (m1 + m2 + m_v)}
      # -- single masses: the thesis's PSO width over its IAM width, per ICR; ours against the vertex method
      th_pso_over_iam_m1: &tpi {kind: formula, expr: abs(pu - pl) / abs(iu - il),
                                vars: {pu: {thesis: "3.4", quantity: upper_bound, method: PSO}, pl: {thesis: "3.4", quantity: lower_bound, method: PSO},
                                       iu: {thesis: "3.4", quantity: upper_bound, method: IAM}, il: {thesis: "3.4", quantity: lower_bound, method: IAM}}}
      th_pso_over_iam_m2: {<<: *tpi, vars: {pu: {thesis: "3.5", quantity: upper_bound, method: PSO}, pl: {thesis: "3.5", quantity: lower_bound, method: PSO},
                                            iu: {thesis: "3.5", quantity: upper_bound, method: IAM}, il: {thesis: "3.5", quantity: lower_bound, method: IAM}}}
      th_pso_over_iam_m_v: {<<: *tpi, vars: {pu: {thesis: "3.6", quantity: upper_bound, method: PSO}, pl: {thesis: "3.6", quantity: lower_bound, method: PSO},
                                             iu: {thesis: "3.6", quantity: upper_bound, method: IAM}, il: {thesis: "3.6", quantity: lower_bound, method: IAM}}}
      pso_vs_vertex_masses: {kind: formula, expr: abs(p - v) / abs(v), vars: {p: {product: *t3m, column: value, where: {output: lhnpso}}, v: {product: *t3m, column: value, where: {output: vertex}}}}
      iam_vs_vertex_masses: {kind: formula, expr: abs(p - v) / abs(v), vars: {p: {product: *t3m, column: value, where: {output: iam}}, v: {product: *t3m, column: value, where: {output: vertex}}}}
      # -- E (Table 3.8) vs I (Table 3.9)
      th_e_vs_i_iam: {kind: ratio, a: {thesis: "3.8", method: IAM}, b: {thesis: "3.9", method: IAM}}
      th_e_vs_i_pso: {kind: ratio, a: {thesis: "3.8", method: PSO}, b: {thesis: "3.9", method: PSO}}
      e_vs_i_ours: {kind: ratio, a: {product: table_3_8, column: value}, b: {product: table_3_9, column: value}, per: output}
      # -- printed 'Lower' over printed 'Upper' IAM column, per ICR (above 1: the headers are swapped)
      printed_lo_over_up_3_4: &plu {kind: ratio, a: {thesis: "3.4", quantity: lower_bound, method: IAM}, b: {thesis: "3.4", quantity: upper_bound, method: IAM}}
      printed_lo_over_up_3_5: {<<: *plu, a: {thesis: "3.5", quantity: lower_bound, method: IAM}, b: {thesis: "3.5", quantity: upper_bound, method: IAM}}
      printed_lo_over_up_3_6: {<<: *plu, a: {thesis: "3.6", quantity: lower_bound, method: IAM}, b: {thesis: "3.6", quantity: upper_bound, method: IAM}}
      printed_lo_over_up_3_7: {<<: *plu, a: {thesis: "3.7", quantity: lower_bound, method: IAM}, b: {thesis: "3.7", quantity: upper_bound, method: IAM}}
      printed_lo_over_up_3_8: {<<: *plu, a: {thesis: "3.8", quantity: lower_bound, method: IAM}, b: {thesis: "3.8", quantity: upper_bound, method: IAM}}
      printed_lo_over_up_3_9: {<<: *plu, a: {thesis: "3.9", quantity: lower_bound, method: IAM}, b: {thesis: "3.9", quantity: upper_bound, method: IAM}}
      printed_lo_over_up_3_10: {<<: *plu, a: {thesis: "3.10", quantity: lower_bound, method: IAM}, b: {thesis: "3.10", quantity: upper_bound, method: IAM}}
      printed_lo_3_4: {kind: stats, of: {thesis: "3.4", quantity: lower_bound, method: IAM}, key: param_value}
      printed_lo_3_5: {kind: stats, of: {thesis: "3.5", quantity: lower_bound, method: IAM}, key: param_value}
      printed_lo_3_6: {kind: stats, of: {thesis: "3.6", quantity: lower_bound, method: IAM}, key: param_value}
      ours_lower_above_upper:
        kind: formula
        expr: sum(lo > hi)
        vars:
          lo: {product: *t3, column: value, where: {variable: lower}}
          hi: {product: *t3, column: value, where: {variable: upper}}
      ours_bounds: {kind: count, product: *t3, where: {variable: lower}}
      # -- IAM vs LHNPSO, all six parameters at ICR 0.1
      th_diff_all6: {kind: stats, of: {thesis: "3.10", quantity: difference_percent, where: {param_value: 0.1}}}
      th_iam_inside_pso_all6:
        kind: formula
        expr: (pl <= il) & (pu >= iu)
        vars: {pu: {thesis: "3.10", quantity: upper_bound, method: PSO, where: {param_value: 0.1}},
               pl: {thesis: "3.10", quantity: lower_bound, method: PSO, where: {param_value: 0.1}},
               iu: {thesis: "3.10", quantity: upper_bound, method: IAM, where: {param_value: 0.1}},
               il: {thesis: "3.10", quantity: lower_bound, method: IAM, where: {param_value: 0.1}}}
      pso_vs_iam_lower:
        kind: ratio
        a: {product: table_3_10, column: value, where: {case: &all01 [table3_10_icr0.1, table3_10_axles_icr0.1], variable: lower, output: lhnpso}}
        b: {product: table_3_10, column: value, where: {case: *all01, variable: lower, output: iam}}
        key: time
        per: case
      pso_vs_iam_upper:
        kind: ratio
        a: {product: table_3_10, column: value, where: {case: *all01, variable: upper, output: lhnpso}}
        b: {product: table_3_10, column: value, where: {case: *all01, variable: upper, output: iam}}
        key: time
        per: case
      pso_vs_iam_range:
        kind: formula
        expr: (pu - pl) / (iu - il)
        key: time
        per: case
        vars:
          pu: {product: table_3_10, column: value, where: {case: *all01, variable: upper, output: lhnpso}}
          pl: {product: table_3_10, column: value, where: {case: *all01, variable: lower, output: lhnpso}}
          iu: {product: table_3_10, column: value, where: {case: *all01, variable: upper, output: iam}}
          il: {product: table_3_10, column: value, where: {case: *all01, variable: lower, output: iam}}
      # -- Table 3.3: LHNPSO vs uniform interval MC, E alone
      t33_outside:
        kind: formula
        expr: sum(ml < pl - 1e-15) + sum(mu > pu + 1e-15)
        vars:
          pl: {product: table_3_3, column: value, where: {variable: lower, output: lhnpso}}
          ml: {product: table_3_3, column: value, where: {variable: lower, output: mcsm_interval}}
          pu: {product: table_3_3, column: value, where: {variable: upper, output: lhnpso}}
          mu: {product: table_3_3, column: value, where: {variable: upper, output: mcsm_interval}}
      t33_vs_pso:
        kind: formula
        expr: 100 * abs(m - p) / abs(p)
        vars:
          p: {product: table_3_3, column: value, where: {output: lhnpso}}
          m: {product: table_3_3, column: value, where: {output: mcsm_interval}}
      t33_thesis_diff: {kind: stats, of: {thesis: "3.3", quantity: difference_percent}}
      n_mc: {kind: value, of: {case: table3_8_icr0.1, key: samples.mc}}
      t33_expected_gap:  # best of n uniform samples of a monotone response: range / (n + 1) short of the bound
        kind: formula
        expr: 100 * (pu - pl) / (n + 1) / pu
        vars:
          pu: {product: table_3_3, column: value, where: {variable: upper, output: lhnpso}}
          pl: {product: table_3_3, column: value, where: {variable: lower, output: lhnpso}}
          n: {case: table3_8_icr0.1, key: samples.mc}
      t33_thesis_implied_n:  # the n whose expected shortfall range / (n + 1) is the thesis's mean printed one
        kind: formula
        expr: (pu - pl) / (((pu - mu) + (ml - pl)) / 2) - 1
        vars:
          pu: {thesis: "3.3", quantity: upper_bound, method: PSO}
          pl: {thesis: "3.3", quantity: lower_bound, method: LHNPSO}
          mu: {thesis: "3.3", quantity: upper_bound, method: MCSM}
          ml: {thesis: "3.3", quantity: lower_bound, method: MCSM}
      # -- Fig 3.5: IAM and vertex bounds against interval MC over the history, all six at ICR 0.1
      f35_iam_lower: &f35 {kind: formula, expr: abs(a - m), key: time,
                           vars: {a: {case: table3_10_icr0.1, output: iam, var: lower}, m: {case: table3_10_icr0.1, output: mcsm_interval, var: lower}}}
      f35_iam_upper: {<<: *f35, vars: {a: {case: table3_10_icr0.1, output: iam, var: upper}, m: {case: table3_10_icr0.1, output: mcsm_interval, var: upper}}}
      f35_vertex_lower: {<<: *f35, vars: {a: {case: table3_10_icr0.1, output: vertex, var: lower}, m: {case: table3_10_icr0.1, output: mcsm_interval, var: lower}}}
      f35_vertex_upper: {<<: *f35, vars: {a: {case: table3_10_icr0.1, output: vertex, var: upper}, m: {case: table3_10_icr0.1, output: mcsm_interval, var: upper}}}
      f35_peak: {kind: stats, of: {case: table3_10_icr0.1, output: iam, var: midpoint}}
      f35_icr: {kind: value, of: {case: table3_10_icr0.1, key: interval.E.icr}}
      f35_freq_shift:  # largest relative change of sqrt(E I / rho) over the box
        kind: formula
        expr: sqrt((1 + icr)**2 / (1 - icr)) - 1
        vars: {icr: {case: table3_10_icr0.1, key: interval.E.icr}}
      # -- transcription-level checks
      t37_mid: {kind: formula, expr: (lo + hi) / 2, key: param_value,
                vars: {lo: {thesis: "3.7", quantity: lower_bound, method: IAM}, hi: {thesis: "3.7", quantity: upper_bound, method: IAM}}}
      t37_hi: {kind: stats, of: {thesis: "3.7", quantity: upper_bound, method: IAM}}
      t37_lo: {kind: stats, of: {thesis: "3.7", quantity: lower_bound, method: IAM}}
      t33_vs_t38_upper: {kind: ratio, a: {thesis: "3.3", quantity: upper_bound, method: PSO}, b: {thesis: "3.8", quantity: upper_bound, method: PSO, where: {param_value: [0.05, 0.08, 0.1]}}, key: param_value}
      t33_vs_t38_lower: {kind: ratio, a: {thesis: "3.3", quantity: lower_bound, method: LHNPSO}, b: {thesis: "3.8", quantity: lower_bound, method: PSO, where: {param_value: [0.05, 0.08, 0.1]}}, key: param_value}
      t33_upper: {kind: stats, of: {thesis: "3.3", quantity: upper_bound, method: PSO}}
      t38_upper: {kind: stats, of: {thesis: "3.8", quantity: upper_bound, method: PSO, where: {param_value: [0.05, 0.08, 0.1]}}}
      # -- readings
      zeta: {kind: value, of: {case: table3_4_icr0.01, key: bridge.zeta}}
      S: {kind: value, of: {case: table3_4_icr0.01, key: vehicle.S}}
      n_modes: {kind: value, of: {case: table3_4_icr0.01, key: bridge.n_modes}}
      particles: {kind: value, of: {case: table3_4_icr0.01, key: samples.pso_particles}}
      iterations: {kind: value, of: {case: table3_4_icr0.01, key: samples.pso_iterations}}
  chapter4:
    description: >-
      Hybrid probabilistic-interval dynamic analysis of VBI (thesis Chapter 4): half car of
      Table 4.1, rho, E, I Gaussian (COV), m1, m2, m_v interval (ICR); RIMM and optimised
      bounds vs the hybrid simulation method (HSM, outer x inner MC).
    shards: 1  # HSM outer loop of each case split into this many jobs, merged exactly
    defaults:
      # Table 4.1 (= Table 3.2) on the 40 m beam, zeta = 0.05; Eq 4.11: the whole weight
      # (m1 + m2 + m_v) g at x = v t (contact single_point); the Table 4.2 case also with
      # each axle's own load (table4_2_axles).
      vehicle: *halfcar
      bridge: *bridge32
      road: null
      speed: 5.0
      x: 20.0
      solver: decoupled
      dt: 0.001
      random: &rEI05 {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
      interval: &i02 {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
      methods: [deterministic, rimm, rimm_opt, hsm]
      samples: {hsm_outer: 10000, hsm_inner: 10000}
    cases:
      fig4_2a: {label: "COV(rho, E, I) = 0.05, ICR = 0, v = 5 m/s", thesis: {figures: "4.2(a)"},
                interval: {m1: {icr: 0.0}, m2: {icr: 0.0}, m_v: {icr: 0.0}}}
      fig4_2b: {label: "ICR(m1) = 0.2, COV(rho, E, I) = 0.05, v = 5 m/s",
                thesis: {figures: "4.2(b)"}, interval: {m1: {icr: 0.2}}}
      fig4_2c: {label: "ICR(m2) = 0.2, COV(rho, E, I) = 0.05, v = 5 m/s",
                thesis: {figures: "4.2(c)"}, interval: {m2: {icr: 0.2}}}
      fig4_2d: {label: "ICR(m_v) = 0.2, COV(rho, E, I) = 0.05, v = 5 m/s",
                thesis: {figures: "4.2(d)"}, interval: {m_v: {icr: 0.2}}}
      table4_2: {label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                 thesis: {table: "4.2, 4.3", figures: "4.2(e), 4.3(e)"},
                 samples: {pso_particles: 50, pso_iterations: 200},
                 times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]}
      fig4_2f: {label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s",
                thesis: {figures: "4.2(f), 4.3(f)"},
                interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}}
      fig4_2g: {label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 10 m/s",
                thesis: {figures: "4.2(g), 4.3(g)"}, speed: 10.0}
      fig4_2h: {label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                thesis: {figures: "4.2(h), 4.3(h)"},
                random: {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}}}
      fig4_3a: {label: "COV(rho, E, I) = 0, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                thesis: {figures: "4.3(a)"},
                random: {rho: {cov: 0.0}, E: {cov: 0.0}, I: {cov: 0.0}}}
      fig4_3b: {label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                thesis: {figures: "4.3(b)"}, random: {E: {cov: 0.05}}}
      fig4_3c: {label: "COV(I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                thesis: {figures: "4.3(c)"}, random: {I: {cov: 0.05}}}
      fig4_3d: {label: "COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                thesis: {figures: "4.3(d)"}, random: {rho: {cov: 0.05}}}
      table4_2_axles: {label: "Table 4.2 case with contact: axles",
                       thesis: {table: "4.2, 4.3 (beside, axle loads)"},
                       vehicle: {contact: axles},
                       samples: {pso_particles: 50, pso_iterations: 200},
                       times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]}
    products:
      table_4_2: &t42
        kind: values_at_times
        title: "Table 4.2: bounds of the mean midspan deflection at t = 1..7 s, RIMM vs HSM"
        note: &ch4_note >-
          Ours: RIMM (first-order perturbation of the Gaussian rho, E, I; interval extremes of
          m1, m2, m_v) and HSM (outer interval x inner Monte Carlo), decoupled modal solution,
          beside the thesis's RIMM and HSM; the axle-load twin beside.
        cases: [table4_2, table4_2_axles]
        outputs: [rimm, hsm]
        variables: [mean_upper, mean_lower]
        times: [1, 2, 3, 4, 5, 6, 7]
        reference: hsm
        thesis: {table: "4.2", methods: {rimm: RIMM, hsm: HSM}}
        wall_time: true
      table_4_3: {<<: *t42, variables: [std_upper, std_lower],
                  thesis: {table: "4.3", methods: {rimm: RIMM, hsm: HSM}},
                  title: "Table 4.3: bounds of the std of the midspan deflection at t = 1..7 s, RIMM vs HSM"}
      rimm_vs_optimised_vs_hsm:
        kind: method_comparison
        title: "First-order RIMM vs optimised bounds (vertex, LHNPSO) vs HSM for the Table 4.2 case (ours, beyond the thesis)"
        note: >-
          A lower bound is conservative when it is <= HSM's, an upper one when >= HSM's;
          a shortfall within 2 HSM standard errors is within its noise.
        cases: [table4_2, table4_2_axles]
        outputs: [rimm, rimm_opt, rimm_opt_lhnpso, hsm]
        variables: [mean_lower, mean_upper, std_lower, std_upper]
        times: [1, 2, 3, 4, 5, 6, 7]
        reference: hsm
      fig_4_2: &f42
        kind: envelopes
        title: "Fig 4.2: bounds of the mean midspan deflection, RIMM vs HSM"
        note: *ch4_note
        quantity: mean
        cases: [fig4_2a, fig4_2b, fig4_2c, fig4_2d, table4_2, fig4_2f, fig4_2g, fig4_2h]
        panels: ["(a) COV(rho, E, I) = 0.05, ICR = 0", "(b) ICR(m1) = 0.2", "(c) ICR(m2) = 0.2",
                 "(d) ICR(m_v) = 0.2", "(e) ICR(m1, m2, m_v) = 0.2", "(f) ICR(all) = 0.1",
                 "(g) ICR(all) = 0.2, v = 10 m/s", "(h) COV = 0.02, ICR(all) = 0.2"]
        outputs: [rimm, hsm]
        nominal: deterministic
      fig_4_3: {<<: *f42, quantity: std, nominal: null,
                title: "Fig 4.3: bounds of the std of the midspan deflection, RIMM vs HSM",
                cases: [fig4_3a, fig4_3b, fig4_3c, fig4_3d, table4_2, fig4_2f, fig4_2g, fig4_2h],
                panels: ["(a) COV = 0, ICR(all) = 0.2", "(b) COV(E) = 0.05", "(c) COV(I) = 0.05",
                         "(d) COV(rho) = 0.05", "(e) COV(rho, E, I) = 0.05, ICR(all) = 0.2",
                         "(f) ICR(all) = 0.1", "(g) v = 10 m/s", "(h) COV = 0.02"]}
    errata: config/errata/chapter4.md
    checks:
      mean_rimm_vs_thesis: {kind: stats, of: {product: table_4_2, column: vs_thesis_pct, where: {case: table4_2, output: rimm}}}
      mean_hsm_vs_thesis: {kind: stats, of: {product: table_4_2, column: vs_thesis_pct, where: {case: table4_2, output: hsm}}}
      mean_rimm_vs_hsm: {kind: stats, of: {product: table_4_2, column: vs_reference_pct, where: {case: table4_2, output: rimm}}}
      mean_thesis_diff: {kind: stats, of: {product: table_4_2, column: thesis_difference_pct, where: {case: table4_2, output: rimm}}}
      mean_axles_vs_thesis: {kind: stats, of: {product: table_4_2, column: vs_thesis_pct, where: {case: table4_2_axles, output: rimm}}}
      mean_ratio_ours:
        kind: ratio
        a: {product: table_4_2, column: value, where: {case: table4_2, output: rimm, variable: mean_upper}}
        b: {product: table_4_2, column: value, where: {case: table4_2, output: rimm, variable: mean_lower}}
      mean_ratio_thesis:
        kind: ratio
        a: {thesis: "4.2", quantity: mean, method: RIMM, bound: upper}
        b: {thesis: "4.2", quantity: mean, method: RIMM, bound: lower}
      std_thesis_over_ours: {kind: stats, of: {product: table_4_3, column: thesis_over_ours, where: {case: table4_2, output: rimm}}}
      std_rimm_vs_hsm: {kind: stats, of: {product: table_4_3, column: vs_reference_pct, where: {case: table4_2, output: rimm}}}
      std_thesis_upper: {kind: stats, of: {thesis: "4.3", quantity: std, method: RIMM, bound: upper}}
      std_ours_upper: {kind: stats, of: {product: table_4_3, column: value, where: {case: table4_2, output: rimm, variable: std_upper}}}
      mean_cov_rimm:
        kind: ratio
        a: {case: table4_2, output: rimm, var: mean_upper}
        b: {case: fig4_2h, output: rimm, var: mean_upper}
        floor: 0.001
      mean_cov_hsm:
        kind: ratio
        a: {case: table4_2, output: hsm, var: mean_upper}
        b: {case: fig4_2h, output: hsm, var: mean_upper}
        floor: 0.05
      std_cov_scaling:
        kind: ratio
        a: {case: table4_2, output: rimm, var: std_upper}
        b: {case: fig4_2h, output: rimm, var: std_upper}
        floor: 0.001
      e_vs_i_rimm:
        kind: ratio
        a: {case: fig4_3b, output: rimm, var: std_upper}
        b: {case: fig4_3c, output: rimm, var: std_upper}
        floor: 0.001
      e_vs_i_hsm:
        kind: ratio
        a: {case: fig4_3b, output: hsm, var: std_upper}
        b: {case: fig4_3c, output: hsm, var: std_upper}
        floor: 0.001
      rimm_bounds: {kind: count, product: rimm_vs_optimised_vs_hsm, where: {case: table4_2, output: rimm}}
      rimm_not_conservative: {kind: count, product: rimm_vs_optimised_vs_hsm, where: {case: table4_2, output: rimm, verdict: NOT conservative}}
      rimm_within_noise: {kind: count, product: rimm_vs_optimised_vs_hsm, where: {case: table4_2, output: rimm, verdict: within reference noise}}
      rimm_opt_vs_rimm:
        kind: ratio
        a: {product: rimm_vs_optimised_vs_hsm, column: value, where: {case: table4_2, output: rimm_opt}}
        b: {product: rimm_vs_optimised_vs_hsm, column: value, where: {case: table4_2, output: rimm}}
      lhnpso_vs_vertex:
        kind: ratio
        a: {product: rimm_vs_optimised_vs_hsm, column: value, where: {case: table4_2, output: rimm_opt_lhnpso}}
        b: {product: rimm_vs_optimised_vs_hsm, column: value, where: {case: table4_2, output: rimm_opt}}
      hsm_outer: {kind: attr, case: table4_2, output: hsm, attr: samples_hsm_outer}
      hsm_inner: {kind: attr, case: table4_2, output: hsm, attr: samples_hsm_inner}
  chapter5:
    description: >-
      Hybrid random-interval dynamic analysis of VBI on a finite-element bridge (thesis
      Chapter 5): half car (Table 5.1 with I_v, a1, a2, S of Table 3.2) on a 50-element
      Hermite beam (Table 5.2, 10 retained modes), fully coupled Newmark solver, smooth road;
      rho, E, I Gaussian (COV), m1, m2, m_v interval (ICR); RIPM (first order, the thesis),
      RIPM2 (second order, ours) and the hybrid simulation (HSM).
    shards: 1  # raise on a cluster: the HSM outer loop of each case in N jobs, merged exactly
    defaults:
      # Table 5.1 (whose labels swap 'sprung' and 'unsprung': m1, m2 are the axle masses,
      # m_v the body) with I_v, a1, a2, S of Table 3.2; Table 5.2 bridge, rho the mass per
      # unit length (kg/m). zeta = 0.05 in every mode (modal damping, Section 5.5); the
      # thesis gives no time step: dt = 0.001 s as in Chapters 2-4. Smooth road.
      # The model the chapter states (Eqs 5.26-5.41): the coupled half car with two contact
      # points (contact: axles). Beside each table case, its *_single_point twin: the whole
      # weight at x = v t, the reading that reproduces the thesis's printed means (Table 5.3
      # is Table 4.2's single-point result).
      # HSM: the two-contact model by the nested simulation itself (every outer x inner sample
      # a coupled FE run of ~6 ms): 8 outer samples (the vertices of the box, where the
      # extremes sit) x 200 inner Monte Carlo samples in every case. The single-point twins
      # are linear in the one moving force, so their HSM runs by superposition: 10,000 outer
      # x 2,000 inner (one FE run per inner sample). Sizes chosen for the time of the full run
      # (README); each bound's standard error is printed in the tables. Raise them with
      # config/examples/chapter5_hsm_24x2000.yaml (24 x 2,000 two-contact, the twins at the
      # thesis's 10,000 x 10,000), or use samples.hsm_inner_rule.
      vehicle: {<<: *halfcar, contact: axles}
      bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10,
               n_elements: 50}
      road: null
      speed: 5.0
      x: 20.0
      solver: coupled
      dt: 0.001
      random: *rEI05
      interval: *i02
      methods: [deterministic, ripm, ripm2, hsm]
      samples: {hsm_outer: 8, hsm_inner: 200}
    cases:
      fig5_2: {label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0, v = 5 m/s",
               thesis: {figures: "5.2", parameters: "Tables 5.1, 5.2"},
               interval: {m1: {icr: 0.0}, m2: {icr: 0.0}, m_v: {icr: 0.0}}}
      fig5_3: {label: "COV(rho, E, I) = 0.05, ICR(m1) = 0.1, v = 5 m/s",
               thesis: {figures: "5.3", parameters: "Tables 5.1, 5.2"}, interval: {m1: {icr: 0.1}}}
      fig5_4: {label: "COV(rho, E, I) = 0.05, ICR(m2) = 0.1, v = 5 m/s",
               thesis: {figures: "5.4", parameters: "Tables 5.1, 5.2"}, interval: {m2: {icr: 0.1}}}
      fig5_5: {label: "COV(rho, E, I) = 0.05, ICR(m_v) = 0.1, v = 5 m/s",
               thesis: {figures: "5.5", parameters: "Tables 5.1, 5.2"}, interval: {m_v: {icr: 0.1}}}
      fig5_6: {label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 10 m/s",
               thesis: {figures: "5.6", parameters: "Tables 5.1, 5.2"}, speed: 10.0,
               interval: &i01 {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}}
      fig5_9: {label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s",
               thesis: {figures: "5.9", parameters: "Tables 5.1, 5.2"},
               random: {E: {cov: 0.05}}, interval: *i01}
      fig5_11: {label: "COV(I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                thesis: {figures: "5.11", parameters: "Tables 5.1, 5.2"}, random: {I: {cov: 0.05}}}
      fig5_15: {label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.1, v = 5 m/s",
                thesis: {figures: "5.15", parameters: "Tables 5.1, 5.2"},
                random: &rEI02 {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}},
                interval: *i01}
      fig5_17: {label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 10 m/s",
                thesis: {figures: "5.17", parameters: "Tables 5.1, 5.2"}, speed: 10.0,
                random: *rEI02}
      # the table cases (Tables 5.3-5.10, also drawn in figures), and their two-axle twins
      table5_3: &t53 {label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                      thesis: {table: "5.3", figures: "5.10", parameters: "Tables 5.1, 5.2"},
                      random: {E: {cov: 0.05}},
                      times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]}
      table5_4: {<<: *t53, label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 10 m/s",
                 thesis: {table: "5.4", parameters: "Tables 5.1, 5.2"}, speed: 10.0,
                 times: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]}
      table5_5: {<<: *t53, label: "COV(E) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                 thesis: {table: "5.5", parameters: "Tables 5.1, 5.2"}, random: {E: {cov: 0.02}}}
      table5_6: {<<: *t53, label: "COV(I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                 thesis: {table: "5.6", parameters: "Tables 5.1, 5.2"}, random: {I: {cov: 0.02}}}
      table5_7: {<<: *t53, label: "COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                 thesis: {table: "5.7", figures: "5.12", parameters: "Tables 5.1, 5.2"},
                 random: {rho: {cov: 0.05}}}
      table5_8: {<<: *t53, label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                 thesis: {table: "5.8", figures: "5.7, 5.14", parameters: "Tables 5.1, 5.2"},
                 random: *rEI05}
      table5_9: {<<: *t53, label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s",
                 thesis: {table: "5.9", figures: "5.8, 5.16", parameters: "Tables 5.1, 5.2"},
                 random: *rEI02}
      table5_10: {<<: *t53, label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s",
                  thesis: {table: "5.10", figures: "5.13", parameters: "Tables 5.1, 5.2"},
                  random: *rEI05, interval: *i01}
      table5_3_single_point: &t53s {<<: *t53, vehicle: {contact: single_point},
                             label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, single-point load",
                             thesis: {table: "5.3 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                             samples: {hsm_outer: 10000, hsm_inner: 2000}}
      table5_4_single_point: {<<: *t53s, label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 10 m/s, single-point load",
                       thesis: {table: "5.4 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                       speed: 10.0, times: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]}
      table5_5_single_point: {<<: *t53s, label: "COV(E) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, single-point load",
                       thesis: {table: "5.5 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                       random: {E: {cov: 0.02}}}
      table5_6_single_point: {<<: *t53s, label: "COV(I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, single-point load",
                       thesis: {table: "5.6 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                       random: {I: {cov: 0.02}}}
      table5_7_single_point: {<<: *t53s, label: "COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, single-point load",
                       thesis: {table: "5.7 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                       random: {rho: {cov: 0.05}}}
      table5_8_single_point: {<<: *t53s, label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, single-point load",
                       thesis: {table: "5.8 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                       random: *rEI05}
      table5_9_single_point: {<<: *t53s, label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, single-point load",
                       thesis: {table: "5.9 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                       random: *rEI02}
      table5_10_single_point: {<<: *t53s, label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s, single-point load",
                        thesis: {table: "5.10 (beside: the thesis's single-point reading)", parameters: "Tables 5.1, 5.2"},
                        random: *rEI05, interval: *i01}
    products:
      table_5_3: &t5
        kind: values_at_times
        title: "Table 5.3: bounds of the mean, COV(E) = 0.05 (the text says COV(all)), ICR(all) = 0.2, v = 5 m/s"
        note: &ch5_note >-
          Ours: RIPM (first order, Eq 5.48), RIPM2 (second order, ours), HSM (outer interval x
          inner Monte Carlo) of the half car with two contact points coupled to the
          50-element Hermite beam (Newmark), beside the thesis's RIPM and HSM; beside it the
          single-point reading (the whole weight at x = v t) that reproduces the thesis's
          printed means.
        cases: [table5_3, table5_3_single_point]
        outputs: [ripm, ripm2, hsm]
        variables: [mean_upper, mean_lower]
        times: [1, 2, 3, 4, 5, 6, 7]
        reference: hsm
        thesis: {table: "5.3", methods: {ripm: RIPM, hsm: HSM}}
        wall_time: true
      table_5_4: {<<: *t5, cases: [table5_4, table5_4_single_point], variables: [std_upper, std_lower],
                  times: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5],
                  thesis: {table: "5.4", methods: {ripm: RIMM, hsm: HSM}},
                  title: "Table 5.4: bounds of the std, COV(E) = 0.05, ICR(all) = 0.2, v = 10 m/s"}
      table_5_5: {<<: *t5, cases: [table5_5, table5_5_single_point], variables: [std_upper, std_lower],
                  thesis: {table: "5.5", methods: {ripm: RIMM, hsm: HSM}},
                  title: "Table 5.5: bounds of the std, COV(E) = 0.02, ICR(all) = 0.2, v = 5 m/s"}
      table_5_6: {<<: *t5, cases: [table5_6, table5_6_single_point], variables: [std_upper, std_lower],
                  thesis: {table: "5.6", methods: {ripm: RIMM, hsm: HSM}},
                  title: "Table 5.6: bounds of the std, COV(I) = 0.02, ICR(all) = 0.2, v = 5 m/s"}
      table_5_7: {<<: *t5, cases: [table5_7, table5_7_single_point], variables: [std_upper, std_lower],
                  thesis: {table: "5.7", methods: {ripm: RIMM, hsm: HSM}},
                  title: "Table 5.7: bounds of the std, COV(rho) = 0.05, ICR(all) = 0.2, v = 5 m/s"}
      table_5_8: {<<: *t5, cases: [table5_8, table5_8_single_point], variables: [std_upper, std_lower],
                  thesis: {table: "5.8", methods: {ripm: RIMM, hsm: HSM}},
                  title: "Table 5.8: bounds of the std, COV(rho, E, I) = 0.05, ICR(all) = 0.2, v = 5 m/s"}
      table_5_9: {<<: *t5, cases: [table5_9, table5_9_single_point], variables: [std_upper, std_lower],
                  thesis: {table: "5.9", methods: {ripm: RIMM, hsm: HSM}},
                  title: "Table 5.9: bounds of the std, COV(rho, E, I) = 0.02, ICR(all) = 0.2, v = 5 m/s"}
      table_5_10: {<<: *t5, cases: [table5_10, table5_10_single_point], variables: [std_upper, std_lower],
                   thesis: {table: "5.10", methods: {ripm: RIMM, hsm: HSM}},
                   title: "Table 5.10: bounds of the std, COV(rho, E, I) = 0.05, ICR(all) = 0.1, v = 5 m/s"}
      fe_coupled_vs_analytic_decoupled:
        kind: solver_comparison
        title: "FE coupled (Chapter 5) vs analytic coupled and analytic decoupled deterministic responses, every Chapter 5 case (ours, beyond the thesis)"
        note: What the Chapters 2-4 simplification costs.
        cases: [fig5_2, fig5_3, fig5_4, fig5_5, fig5_6, fig5_9, fig5_11, fig5_15, fig5_17,
                table5_3, table5_4, table5_5, table5_6, table5_7, table5_8, table5_9, table5_10,
                table5_3_single_point, table5_4_single_point, table5_5_single_point, table5_6_single_point, table5_7_single_point,
                table5_8_single_point, table5_9_single_point, table5_10_single_point]
        outputs: [deterministic, deterministic_analytic_coupled, deterministic_decoupled]
      ripm_first_vs_second_vs_hsm:
        kind: method_comparison
        title: "First-order RIPM vs second-order RIPM2 vs HSM for the table cases (ours, beyond the thesis)"
        note: *ch5_note
        cases: [table5_3, table5_5, table5_6, table5_7, table5_8, table5_9, table5_10,
                table5_3_single_point, table5_5_single_point, table5_6_single_point, table5_7_single_point, table5_8_single_point,
                table5_9_single_point, table5_10_single_point]
        outputs: [ripm, ripm2, hsm]
        variables: [mean_lower, mean_upper, std_lower, std_upper]
        times: [1, 2, 3, 4, 5, 6, 7]
        reference: hsm
      fig_5_2: &f5
        kind: envelopes
        title: "Fig 5.2: Mean value of displacement response of bridge at mid-span (all parameters random: COV(rho, E, I) = 0.05, ICR = 0, v = 5 m/s)"
        note: *ch5_note
        quantity: mean
        cases: [fig5_2]
        outputs: [ripm, hsm, ripm2]
        nominal: deterministic
      fig_5_3: {<<: *f5, cases: [fig5_3], title: "Fig 5.3: Displacement response of bridge at mid-span (COV(rho, E, I) = 0.05, ICR(m1) = 0.1, v = 5 m/s)"}
      fig_5_4: {<<: *f5, cases: [fig5_4], title: "Fig 5.4: Displacement response of bridge at mid-span (COV(rho, E, I) = 0.05, ICR(m2) = 0.1, v = 5 m/s)"}
      fig_5_5: {<<: *f5, cases: [fig5_5], title: "Fig 5.5: Displacement response of bridge at mid-span (COV(rho, E, I) = 0.05, ICR(m_v) = 0.1, v = 5 m/s)"}
      fig_5_6: {<<: *f5, cases: [fig5_6], title: "Fig 5.6: Displacement response of bridge at mid-span (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 10 m/s)"}
      fig_5_7: {<<: *f5, cases: [table5_8, table5_8_single_point], title: "Fig 5.7: Displacement response of bridge at mid-span (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s; caption missing in the thesis text, read from Section 5.5)"}
      fig_5_8: {<<: *f5, cases: [table5_9, table5_9_single_point], title: "Fig 5.8: Displacement response of bridge at mid-span (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"}
      fig_5_9: {<<: *f5, quantity: std, nominal: null, cases: [fig5_9], title: "Fig 5.9: Standard deviation of bridge displacement at mid-span (COV(E) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s)"}
      fig_5_10: {<<: *f5, quantity: std, nominal: null, cases: [table5_3, table5_3_single_point], title: "Fig 5.10: Standard deviation of bridge displacement at mid-span (COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"}
      fig_5_11: {<<: *f5, quantity: std, nominal: null, cases: [fig5_11], title: "Fig 5.11: Standard deviation of bridge displacement at mid-span (COV(I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"}
      fig_5_12: {<<: *f5, quantity: std, nominal: null, cases: [table5_7, table5_7_single_point], title: "Fig 5.12: Standard deviation of bridge displacement at mid-span (COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"}
      fig_5_13: {<<: *f5, quantity: std, nominal: null, cases: [table5_10, table5_10_single_point], title: "Fig 5.13: Standard deviation of bridge displacement at mid-span (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s)"}
      fig_5_14: {<<: *f5, quantity: std, nominal: null, cases: [table5_8, table5_8_single_point], title: "Fig 5.14: Standard deviation of bridge displacement at mid-span (COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"}
      fig_5_15: {<<: *f5, quantity: std, nominal: null, cases: [fig5_15], title: "Fig 5.15: Standard deviation of bridge displacement at mid-span (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.1, v = 5 m/s)"}
      fig_5_16: {<<: *f5, quantity: std, nominal: null, cases: [table5_9, table5_9_single_point], title: "Fig 5.16: Standard deviation of bridge displacement at mid-span (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s)"}
      fig_5_17: {<<: *f5, quantity: std, nominal: null, cases: [fig5_17], title: "Fig 5.17: Standard deviation of bridge displacement at mid-span (COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 10 m/s)"}
    errata: config/errata/chapter5.md
    checks:
      # -- readings
      I_v: {kind: value, of: {case: table5_3, key: vehicle.I_v}}
      a1: {kind: value, of: {case: table5_3, key: vehicle.a1}}
      a2: {kind: value, of: {case: table5_3, key: vehicle.a2}}
      S: {kind: value, of: {case: table5_3, key: vehicle.S}}
      n_elements: {kind: value, of: {case: table5_3, key: bridge.n_elements}}
      n_modes: {kind: value, of: {case: table5_3, key: bridge.n_modes}}
      zeta: {kind: value, of: {case: table5_3, key: bridge.zeta}}
      # -- Table 5.3: Table 4.2's values? which load model reproduces it?
      t53_like_t42: {kind: formula, expr: sum(abs(a / b - 1) < 0.001), vars: {a: {thesis: "5.3", quantity: mean}, b: {thesis: "4.2", quantity: mean}}}
      t53_as_t42: {kind: formula, expr: sum(a == b), vars: {a: {thesis: "5.3", quantity: mean}, b: {thesis: "4.2", quantity: mean}}}
      t53_printed: {kind: stats, of: {thesis: "5.3", quantity: mean}}
      mean_sp_ripm: {kind: stats, of: {product: table_5_3, column: vs_thesis_pct, where: {case: table5_3_single_point, output: ripm, variable: [mean_upper, mean_lower]}}}
      mean_sp_hsm: {kind: stats, of: {product: table_5_3, column: vs_thesis_pct, where: {case: table5_3_single_point, output: hsm, variable: [mean_upper, mean_lower]}}}
      mean_ax_ripm: {kind: stats, of: {product: table_5_3, column: vs_thesis_pct, where: {case: table5_3, output: ripm, variable: [mean_upper, mean_lower]}}, per: time_s}
      mean_ax_hsm: {kind: stats, of: {product: table_5_3, column: vs_thesis_pct, where: {case: table5_3, output: hsm, variable: [mean_upper, mean_lower]}}}
      # -- Table 5.3's difference column, recomputed from its printed values
      t53_diff: {kind: stats, of: {thesis: "5.3", quantity: difference_percent}, key: [time_s, bound]}
      t53_beyond_rounding:  # |printed - recomputed| beyond what rounding the printed values allows (1 if so)
        kind: formula
        # half a unit of the printed values' last digit (1e-5 m) in each, and of the printed difference (0.01 %)
        expr: abs(d - 100 * abs(r - h) / h) > 100 * 0.5e-5 * (1 / h + r / h**2) + 0.005
        key: [time_s, bound]
        vars:
          r: {thesis: "5.3", quantity: mean, method: RIPM}
          h: {thesis: "5.3", quantity: mean, method: HSM}
          d: {thesis: "5.3", quantity: difference_percent}
      t53_rounding:  # what rounding allows, per row
        kind: formula
        expr: 100 * 0.5e-5 * (1 / h + r / h**2) + 0.005
        vars: {r: {thesis: "5.3", quantity: mean, method: RIPM}, h: {thesis: "5.3", quantity: mean, method: HSM}}
      t53_printed_minus_recomputed:
        kind: formula
        expr: d - 100 * abs(r - h) / h
        key: [time_s, bound]
        vars:
          r: {thesis: "5.3", quantity: mean, method: RIPM}
          h: {thesis: "5.3", quantity: mean, method: HSM}
          d: {thesis: "5.3", quantity: difference_percent}
      t53_recomputed:
        kind: formula
        expr: 100 * abs(r - h) / h
        key: [time_s, bound]
        vars: {r: {thesis: "5.3", quantity: mean, method: RIPM}, h: {thesis: "5.3", quantity: mean, method: HSM}}
      mean_ripm_vs_hsm: {kind: stats, of: {product: table_5_3, column: vs_reference_pct, where: {output: ripm, variable: [mean_upper, mean_lower]}}, per: case}
      mean_ripm2_vs_hsm: {kind: stats, of: {product: table_5_3, column: vs_reference_pct, where: {output: ripm2, variable: [mean_upper, mean_lower]}}, per: case}
      mean_ripm_z:  # |RIPM - HSM| in HSM standard errors
        kind: formula
        expr: abs(r - h) / se
        per: case
        vars:
          r: {product: table_5_3, column: value, where: {output: ripm, variable: [mean_lower, mean_upper]}}
          h: {product: table_5_3, column: value, where: {output: hsm, variable: [mean_lower, mean_upper]}}
          se: {product: table_5_3, column: reference_se, where: {output: hsm, variable: [mean_lower, mean_upper]}}
      # -- the std tables 5.4-5.10: thesis over ours, and how they vary in time
      std_thesis_over_ours: {kind: stats, of: {product: &t5s [table_5_4, table_5_5, table_5_6, table_5_7, table_5_8, table_5_9, table_5_10], column: thesis_over_ours, where: {output: ripm, case: &main5 ["table5_?", "table5_10"]}}, per: product}
      std_thesis_over_ours_sp: {kind: stats, of: {product: *t5s, column: thesis_over_ours, where: {output: ripm, case: "*_single_point"}}, per: product}
      std_thesis_upper: {kind: stats, of: {product: *t5s, column: thesis_value, where: {output: ripm, case: *main5, variable: std_upper}}, per: product}
      std_ours_upper: {kind: stats, of: {product: *t5s, column: value, where: {output: ripm, case: *main5, variable: std_upper}}, per: product}
      headed_rimm: {kind: stats, of: [{thesis: "5.4", method: RIMM}, {thesis: "5.5", method: RIMM}, {thesis: "5.6", method: RIMM}, {thesis: "5.7", method: RIMM}, {thesis: "5.8", method: RIMM}, {thesis: "5.9", method: RIMM}, {thesis: "5.10", method: RIMM}]}
      # -- Table 5.7 (rho alone): the std against the dynamic part of the response
      dyn_t57: {kind: formula, expr: max(abs(w - ws)), vars: {w: {case: table5_7, output: deterministic}, ws: {case: table5_7, output: deterministic, var: static_deflection}}}
      dyn_t57_sp: {kind: formula, expr: max(abs(w - ws)), vars: {w: {case: table5_7_single_point, output: deterministic}, ws: {case: table5_7_single_point, output: deterministic, var: static_deflection}}}
      t57_thesis_upper: {kind: stats, of: {thesis: "5.7", quantity: std, method: RIMM, bound: upper}, key: time_s}
      t57_ours_upper: {kind: stats, of: {product: table_5_7, column: value, where: {case: table5_7, output: ripm, variable: std_upper}}, key: time_s}
      t57_ours_max: {kind: stats, of: {case: table5_7, output: ripm, var: std_upper}}
      t57_ours_max_sp: {kind: stats, of: {case: table5_7_single_point, output: ripm, var: std_upper}}
      speed_t57: {kind: value, of: {case: table5_7, key: speed}}
      # -- lower over upper std bound per table (the ICR)
      lo_over_up_thesis: {kind: ratio, a: {product: *t5s, column: thesis_value, where: {output: ripm, case: *main5, variable: std_lower}}, b: {product: *t5s, column: thesis_value, where: {output: ripm, case: *main5, variable: std_upper}}, per: product}
      lo_over_up_ours: {kind: ratio, a: {product: *t5s, column: value, where: {output: ripm, case: *main5, variable: std_lower}}, b: {product: *t5s, column: value, where: {output: ripm, case: *main5, variable: std_upper}}, per: product}
      icr_t57: {kind: value, of: {case: table5_7, key: interval.m1.icr}}
      icr_t510: {kind: value, of: {case: table5_10, key: interval.m1.icr}}
      icr_others: {kind: stats, of: [{case: table5_4, key: interval.m1.icr}, {case: table5_6, key: interval.m1.icr}, {case: table5_8, key: interval.m1.icr}, {case: table5_9, key: interval.m1.icr}]}
      # -- one random parameter (Table 5.5, COV(E)) vs all three (Table 5.9), same COV
      t55_above_t59: {kind: formula, expr: a > b, vars: {a: {thesis: "5.5", quantity: std, method: RIMM, bound: upper}, b: {thesis: "5.9", quantity: std, method: RIMM, bound: upper}}}
      t59_over_t55_ours: {kind: ratio, a: {product: table_5_9, column: value, where: {case: table5_9, output: ripm, variable: std_upper}}, b: {product: table_5_5, column: value, where: {case: table5_5, output: ripm, variable: std_upper}}}
      cov_t55: {kind: value, of: {case: table5_5, key: random.E.cov}}
      cov_t59: {kind: value, of: {case: table5_9, key: random.E.cov}}
      # -- Table 5.5's lower block against Table 5.6's in reverse time order
      t55_lo_vs_t56_rev: {kind: formula, expr: abs(a / flip(b) - 1), vars: {a: {thesis: "5.5", quantity: std, method: RIMM, bound: lower}, b: {thesis: "5.6", quantity: std, method: RIMM, bound: lower}}}
      t55_lo_as_t56_rev_hsm: {kind: formula, expr: a == flip(b), vars: {a: {thesis: "5.5", quantity: std, method: HSM, bound: lower}, b: {thesis: "5.6", quantity: std, method: HSM, bound: lower}}}
      t55_lo_above_up: {kind: formula, expr: lo > up, key: time_s, vars: {lo: {thesis: "5.5", quantity: std, method: RIMM, bound: lower}, up: {thesis: "5.5", quantity: std, method: RIMM, bound: upper}}}
      t55_up_as_t56_hsm: {kind: formula, expr: a == b, vars: {a: {thesis: "5.5", quantity: std, method: HSM, bound: upper}, b: {thesis: "5.6", quantity: std, method: HSM, bound: upper}}}
      t55_vs_t56_ours: {kind: ratio, a: {product: table_5_5, column: value, where: {output: ripm, variable: [std_lower, std_upper]}}, b: {product: table_5_6, column: value, where: {output: ripm, variable: [std_lower, std_upper]}}}
      # -- Table 5.4: its bound headers
      t54_printed_lo_over_up: {kind: ratio, a: {thesis: "5.4", quantity: std, method: RIMM, bound: lower}, b: {thesis: "5.4", quantity: std, method: RIMM, bound: upper}}
      t54_ours_up_over_lo: {kind: ratio, a: {product: table_5_4, column: value, where: {case: table5_4, output: ripm, variable: std_upper}}, b: {product: table_5_4, column: value, where: {case: table5_4, output: ripm, variable: std_lower}}}
      t54_ripm_vs_hsm: {kind: stats, of: {product: table_5_4, column: vs_reference_pct, where: {output: ripm, variable: [std_upper, std_lower]}}, per: case}
      # -- E and I (COV(E) = 0.05: Table 5.3's case; COV(I) = 0.05: Fig 5.11's)
      e_vs_i: {kind: ratio, a: {case: fig5_11, output: ripm, var: std_upper}, b: {case: table5_3, output: ripm, var: std_upper}, floor: 1.0e-6}
      # -- COV scaling (Table 5.8, COV 0.05, over Table 5.9, COV 0.02) and mean bounds independent of the COV
      cov_factor: {kind: formula, expr: a / b, vars: {a: {case: table5_8, key: random.E.cov}, b: {case: table5_9, key: random.E.cov}}}
      cov_scaling: {kind: ratio, a: {case: table5_8, output: ripm, var: std_upper}, b: {case: table5_9, output: ripm, var: std_upper}, floor: 1.0e-6}
      cov_scaling_thesis: {kind: ratio, a: {thesis: "5.8", quantity: std, method: RIMM}, b: {thesis: "5.9", quantity: std, method: RIMM}}
      mean_vs_cov: {kind: ratio, a: {case: table5_8, output: ripm, var: mean_upper}, b: {case: table5_9, output: ripm, var: mean_upper}, floor: 1.0e-6}
      # -- FE coupled against the analytic solutions (every case's deterministic response)
      fe_sp_decoupled: {kind: stats, of: {product: fe_coupled_vs_analytic_decoupled, column: peak_vs_first_pct, where: {output: deterministic_decoupled, case: "*_single_point"}}}
      fe_sp_history: {kind: stats, of: {product: fe_coupled_vs_analytic_decoupled, column: max_history_diff_pct_of_peak, where: {output: deterministic_decoupled, case: "*_single_point"}}}
      fe_ax_decoupled: {kind: stats, of: {product: fe_coupled_vs_analytic_decoupled, column: peak_vs_first_pct, where: {output: deterministic_decoupled, case: &main5all ["fig5_*", "table5_?", "table5_10"]}}}
      fe_ax_history: {kind: stats, of: {product: fe_coupled_vs_analytic_decoupled, column: max_history_diff_pct_of_peak, where: {output: deterministic_decoupled, case: *main5all}}}
      fe_ax_analytic: {kind: stats, of: {product: fe_coupled_vs_analytic_decoupled, column: peak_vs_first_pct, where: {output: deterministic_analytic_coupled, case: *main5all}}}
      fe_ax_interaction:  # analytic coupled vs analytic decoupled peak, %
        kind: formula
        expr: 100 * (a - d) / d
        vars:
          a: {product: fe_coupled_vs_analytic_decoupled, column: peak, where: {output: deterministic_analytic_coupled, case: *main5all}}
          d: {product: fe_coupled_vs_analytic_decoupled, column: peak, where: {output: deterministic_decoupled, case: *main5all}}
      # -- RIPM (first order), RIPM2 (second order) vs HSM, the table cases
      ripm_mean_ax: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm, variable: [mean_lower, mean_upper], case: *main5}}}
      ripm2_mean_ax: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm2, variable: [mean_lower, mean_upper], case: *main5}}}
      ripm_std_ax: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm, variable: [std_lower, std_upper], case: *main5}}}
      ripm2_std_ax: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm2, variable: [std_lower, std_upper], case: *main5}}}
      ripm_mean_sp: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm, variable: [mean_lower, mean_upper], case: "*_single_point"}}}
      ripm2_mean_sp: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm2, variable: [mean_lower, mean_upper], case: "*_single_point"}}}
      ripm_std_sp: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm, variable: [std_lower, std_upper], case: "*_single_point"}}}
      ripm2_std_sp: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm2, variable: [std_lower, std_upper], case: "*_single_point"}}}
      hsm_se_std:  # the standard error of an HSM std bound, % of it
        kind: formula
        expr: 100 * se / v
        vars:
          se: {product: ripm_first_vs_second_vs_hsm, column: reference_se, where: {output: hsm, variable: [std_lower, std_upper]}}
          v: {product: ripm_first_vs_second_vs_hsm, column: value, where: {output: hsm, variable: [std_lower, std_upper]}}
      inner_draw_std:  # realised std of the standardised inner draws of HSM, per case and random parameter
        kind: stats
        of: [{case: table5_3, output: hsm, attr: inner_draw_std_E}, {case: table5_5, output: hsm, attr: inner_draw_std_E},
             {case: table5_6, output: hsm, attr: inner_draw_std_I}, {case: table5_7, output: hsm, attr: inner_draw_std_rho},
             {case: table5_8, output: hsm, attr: inner_draw_std_rho}, {case: table5_8, output: hsm, attr: inner_draw_std_E},
             {case: table5_8, output: hsm, attr: inner_draw_std_I}, {case: table5_9, output: hsm, attr: inner_draw_std_rho},
             {case: table5_9, output: hsm, attr: inner_draw_std_E}, {case: table5_9, output: hsm, attr: inner_draw_std_I},
             {case: table5_10, output: hsm, attr: inner_draw_std_rho}, {case: table5_10, output: hsm, attr: inner_draw_std_E},
             {case: table5_10, output: hsm, attr: inner_draw_std_I},
             {case: table5_3_single_point, output: hsm, attr: inner_draw_std_E}, {case: table5_5_single_point, output: hsm, attr: inner_draw_std_E},
             {case: table5_6_single_point, output: hsm, attr: inner_draw_std_I}, {case: table5_7_single_point, output: hsm, attr: inner_draw_std_rho},
             {case: table5_8_single_point, output: hsm, attr: inner_draw_std_rho}, {case: table5_8_single_point, output: hsm, attr: inner_draw_std_E},
             {case: table5_8_single_point, output: hsm, attr: inner_draw_std_I}, {case: table5_9_single_point, output: hsm, attr: inner_draw_std_rho},
             {case: table5_9_single_point, output: hsm, attr: inner_draw_std_E}, {case: table5_9_single_point, output: hsm, attr: inner_draw_std_I},
             {case: table5_10_single_point, output: hsm, attr: inner_draw_std_rho}, {case: table5_10_single_point, output: hsm, attr: inner_draw_std_E},
             {case: table5_10_single_point, output: hsm, attr: inner_draw_std_I}]
      draw_std_t53: {kind: value, of: {case: table5_3, output: hsm, attr: inner_draw_std_E}}
      ripm2_std_t53: {kind: stats, of: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm2, variable: [std_lower, std_upper], case: table5_3}}}
      worst_std:  # the largest |RIPM - HSM| of a std bound, where RIPM's bound is not 0
        kind: formula
        expr: where(v > 0, abs(r), 0)
        key: [case, time_s, variable]
        vars: &worst_vars
          r: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm, variable: [std_lower, std_upper]}}
          v: {product: ripm_first_vs_second_vs_hsm, column: value, where: {output: ripm, variable: [std_lower, std_upper]}}
          r2: {product: ripm_first_vs_second_vs_hsm, column: vs_reference_pct, where: {output: ripm2, variable: [std_lower, std_upper]}}
      worst_std_ripm: {kind: formula, expr: "sum(where((v > 0) & (abs(r) == max(where(v > 0, abs(r), 0))), r, 0))", vars: *worst_vars}
      worst_std_ripm2: {kind: formula, expr: "sum(where((v > 0) & (abs(r) == max(where(v > 0, abs(r), 0))), r2, 0))", vars: *worst_vars}
      ripm2_closer: {kind: formula, expr: sum(abs(r2) < abs(r)), vars: *worst_vars}
      std_rows: {kind: count, product: ripm_first_vs_second_vs_hsm, where: {output: ripm, variable: [std_lower, std_upper]}}
      zero_lower:  # first-order std lower bounds of exactly 0
        kind: formula
        expr: v == 0
        key: [case, time_s]
        vars: {v: {product: ripm_first_vs_second_vs_hsm, column: value, where: {output: ripm, variable: std_lower}}}
      hsm_outer: {kind: value, of: {case: table5_3, output: hsm, attr: samples_hsm_outer}}
      hsm_inner: {kind: value, of: {case: table5_3, output: hsm, attr: samples_hsm_inner}}
      hsm_outer_sp: {kind: value, of: {case: table5_3_single_point, output: hsm, attr: samples_hsm_outer}}
      hsm_inner_sp: {kind: value, of: {case: table5_3_single_point, output: hsm, attr: samples_hsm_inner}}
