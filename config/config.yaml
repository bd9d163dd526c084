# vbi workflow configuration: thesis Chapters 2-5 at full size (reproduces the thesis's setup;
# Chapter 5's HSM sample sizes are reduced to fit the run time, see its section).
# Validated against workflow/schemas/config.schema.yaml before any job runs.
# A case id names the thesis table/figure the case makes; each job receives only its own case
# section, so editing one case reruns only that case and what is built from it.
# Units: SI; rho is the mass per unit length (kg/m); deflection positive downward.
seed: 20140101
chapters:
  chapter2:
    description: >-
      Probabilistic dynamic analysis of VBI (thesis Chapter 2): moving sprung mass
      (Table 2.1) and quarter car (Tables 2.2/2.3) on a simply supported beam,
      RVFMM (first and second order) validated by MCSM, smooth and rough road.
    cases:
      # -- Example 1 (Section 2.5.1): moving sprung mass, Table 2.1. zeta = 0:
      #    Section 2.3.1 says bridge damping is not considered.
      fig2_3:
        label: "Sprung mass, v = 5 m/s"
        thesis: {figures: "2.3", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic]
      fig2_4:
        label: "Sprung mass, v = 10 m/s"
        thesis: {figures: "2.4", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic]
      fig2_5:
        label: "Sprung mass, v = 10 m/s, COV(m_v) = 0.1"
        thesis: {figures: "2.5", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_v: {cov: 0.1}}
        samples: {mc: 10000}
        sampler: mc
      fig2_6:
        label: "Sprung mass, v = 10 m/s, COV(rho) = 0.1"
        thesis: {figures: "2.6", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {rho: {cov: 0.1}}
        samples: {mc: 10000}
        sampler: mc
      fig2_7:
        label: "Sprung mass, v = 10 m/s, COV(E) = 0.1"
        thesis: {figures: "2.7", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.1}}
        samples: {mc: 10000}
        sampler: mc
      fig2_8:
        label: "Sprung mass, v = 10 m/s, COV(I) = 0.1"
        thesis: {figures: "2.8", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {I: {cov: 0.1}}
        samples: {mc: 10000}
        sampler: mc
      fig2_9:
        label: "Sprung mass, v = 10 m/s, COV(all) = 0.1"
        thesis: {figures: "2.9", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_v: {cov: 0.1}, rho: {cov: 0.1}, E: {cov: 0.1}, I: {cov: 0.1}}
        samples: {mc: 10000}
        sampler: mc
      # -- Example 2 (Section 2.5.2.1): quarter car, Tables 2.2/2.3, smooth road.
      #    k_s = 1.8e5 N/m: Table 2.3 prints 1.8 x 10^(7/2).
      fig2_10:
        label: "Quarter car, v = 5 m/s"
        thesis: {figures: "2.10", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic]
      fig2_11:
        label: "Quarter car, v = 20 m/s"
        thesis: {figures: "2.11", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 20.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic]
      #    Tables 2.4-2.10 (v = 5 m/s). 'm1'/'m2' of Tables 2.4/2.5 read as m_u/m_s (ERRATA).
      table2_4:
        label: "Quarter car, v = 5 m/s, COV(m_u) = 0.05"
        thesis: {table: "2.4", figures: "2.12(b)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_u: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      table2_5:
        label: "Quarter car, v = 5 m/s, COV(m_s) = 0.05"
        thesis: {table: "2.5", figures: "2.12(a)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_s: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      table2_6:
        label: "Quarter car, v = 5 m/s, COV(E) = 0.05"
        thesis: {table: "2.6", figures: "2.12(d)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      table2_7:
        label: "Quarter car, v = 5 m/s, COV(rho) = 0.05"
        thesis: {table: "2.7", figures: "2.12(c)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {rho: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      table2_8:
        label: "Quarter car, v = 5 m/s, COV(I) = 0.05"
        thesis: {table: "2.8", figures: "2.12(e)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {I: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      table2_9:
        label: "Quarter car, v = 5 m/s, COV(all) = 0.05"
        thesis: {table: "2.9", figures: "2.12(f)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_s: {cov: 0.05}, m_u: {cov: 0.05}, rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      table2_10:
        label: "Quarter car, v = 5 m/s, COV(all) = 0.1"
        thesis: {table: "2.10", figures: "2.13, 2.14", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_s: {cov: 0.1}, m_u: {cov: 0.1}, rho: {cov: 0.1}, E: {cov: 0.1}, I: {cov: 0.1}}
        samples: {mc: 10000}
        sampler: mc
      # -- Section 2.5.2.2: road roughness, Eq 2.2 with A_r = 2e-6. Fig 2.17 at v = 20 m/s as its
      #    caption prints; Fig 2.18 (speed not stated) from the v = 5 m/s cases of Fig 2.16.
      fig2_15:
        label: "Quarter car, rough road, v = 5 m/s"
        thesis: {figures: "2.15", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: {A_r: 2.0e-6, n_harmonics: 200}
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic]
      fig2_16_smooth:
        label: "Quarter car, smooth road, v = 5 m/s, COV = 0.05"
        thesis: {figures: "2.16, 2.18", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      fig2_16_rough:
        label: "Quarter car, rough road, v = 5 m/s, COV = 0.05"
        thesis: {figures: "2.16, 2.18", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: {A_r: 2.0e-6, n_harmonics: 200}
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      fig2_17_smooth:
        label: "Quarter car, smooth road, v = 20 m/s, COV = 0.05"
        thesis: {figures: "2.17", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 20.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
      fig2_17_rough:
        label: "Quarter car, rough road, v = 20 m/s, COV = 0.05"
        thesis: {figures: "2.17", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 10}
        road: {A_r: 2.0e-6, n_harmonics: 200}
        speed: 20.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 10000}
        sampler: mc
  chapter3:
    description: >-
      Interval dynamic analysis of VBI (thesis Chapter 3): half car of Table 3.2 on the
      40 m beam at v = 10 m/s; m1, m2, m_v, rho, E, I interval (alone and all six),
      IAM and the vertex method vs LHNPSO (50 particles x 200 iterations) and uniform MC.
    cases:
      # Table 3.2 data; zeta = 0.05: Chapter 3 gives no damping ratio, Chapters 4-5 use 0.05.
      # ICR = half-width / midpoint (Eq 3.1d). Main cases: contact single_point (the whole
      # weight at x = v t, the thesis's Eq 3.13 reading); '_axles' cases: each axle's own load
      # (shown beside them in the tables). Cases whose ids differ only in '_icr<value>' are
      # solved in one workflow job (workflow/rules/chapter3.smk).
      table3_4_icr0.01:
        label: "ICR(m1) = 0.01, single-point load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.02:
        label: "ICR(m1) = 0.02, single-point load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.04:
        label: "ICR(m1) = 0.04, single-point load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.05:
        label: "ICR(m1) = 0.05, single-point load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.08:
        label: "ICR(m1) = 0.08, single-point load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.1:
        label: "ICR(m1) = 0.1, single-point load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a), 3.6", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.01:
        label: "ICR(m2) = 0.01, single-point load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.02:
        label: "ICR(m2) = 0.02, single-point load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.04:
        label: "ICR(m2) = 0.04, single-point load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.05:
        label: "ICR(m2) = 0.05, single-point load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.08:
        label: "ICR(m2) = 0.08, single-point load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.1:
        label: "ICR(m2) = 0.1, single-point load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b), 3.7", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.01:
        label: "ICR(m_v) = 0.01, single-point load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.02:
        label: "ICR(m_v) = 0.02, single-point load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.04:
        label: "ICR(m_v) = 0.04, single-point load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.05:
        label: "ICR(m_v) = 0.05, single-point load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.08:
        label: "ICR(m_v) = 0.08, single-point load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.1:
        label: "ICR(m_v) = 0.1, single-point load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c), 3.8", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.01:
        label: "ICR(rho) = 0.01, single-point load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.02:
        label: "ICR(rho) = 0.02, single-point load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.04:
        label: "ICR(rho) = 0.04, single-point load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.05:
        label: "ICR(rho) = 0.05, single-point load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.08:
        label: "ICR(rho) = 0.08, single-point load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.1:
        label: "ICR(rho) = 0.1, single-point load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d), 3.9", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.01:
        label: "ICR(E) = 0.01, single-point load"
        thesis: {table: "3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.02:
        label: "ICR(E) = 0.02, single-point load"
        thesis: {table: "3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.04:
        label: "ICR(E) = 0.04, single-point load"
        thesis: {table: "3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.05:
        label: "ICR(E) = 0.05, single-point load"
        thesis: {table: "3.3, 3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.05}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.08:
        label: "ICR(E) = 0.08, single-point load"
        thesis: {table: "3.3, 3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.08}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.1:
        label: "ICR(E) = 0.1, single-point load"
        thesis: {table: "3.3, 3.8", figures: "3.4(b), 3.13(e), 3.10", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.1}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.01:
        label: "ICR(I) = 0.01, single-point load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.02:
        label: "ICR(I) = 0.02, single-point load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.04:
        label: "ICR(I) = 0.04, single-point load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.05:
        label: "ICR(I) = 0.05, single-point load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.08:
        label: "ICR(I) = 0.08, single-point load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.1:
        label: "ICR(I) = 0.1, single-point load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f), 3.11", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.01:
        label: "ICR(all six) = 0.01, single-point load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.01}, m2: {icr: 0.01}, m_v: {icr: 0.01}, rho: {icr: 0.01}, E: {icr: 0.01}, I: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.02:
        label: "ICR(all six) = 0.02, single-point load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.02}, m2: {icr: 0.02}, m_v: {icr: 0.02}, rho: {icr: 0.02}, E: {icr: 0.02}, I: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.04:
        label: "ICR(all six) = 0.04, single-point load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.04}, m2: {icr: 0.04}, m_v: {icr: 0.04}, rho: {icr: 0.04}, E: {icr: 0.04}, I: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.05:
        label: "ICR(all six) = 0.05, single-point load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.05}, m2: {icr: 0.05}, m_v: {icr: 0.05}, rho: {icr: 0.05}, E: {icr: 0.05}, I: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.08:
        label: "ICR(all six) = 0.08, single-point load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.08}, m2: {icr: 0.08}, m_v: {icr: 0.08}, rho: {icr: 0.08}, E: {icr: 0.08}, I: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.1:
        label: "ICR(all six) = 0.1, single-point load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g), 3.12", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}, rho: {icr: 0.1}, E: {icr: 0.1}, I: {icr: 0.1}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      # -- the same cases with contact: axles (two axle loads, S = 4.27 m apart)
      table3_4_icr0.01_axles:
        label: "ICR(m1) = 0.01, axles load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.02_axles:
        label: "ICR(m1) = 0.02, axles load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.04_axles:
        label: "ICR(m1) = 0.04, axles load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.05_axles:
        label: "ICR(m1) = 0.05, axles load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.08_axles:
        label: "ICR(m1) = 0.08, axles load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_4_icr0.1_axles:
        label: "ICR(m1) = 0.1, axles load"
        thesis: {table: "3.4", figures: "3.4(a), 3.13(a), 3.6", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.01_axles:
        label: "ICR(m2) = 0.01, axles load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.02_axles:
        label: "ICR(m2) = 0.02, axles load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.04_axles:
        label: "ICR(m2) = 0.04, axles load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.05_axles:
        label: "ICR(m2) = 0.05, axles load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.08_axles:
        label: "ICR(m2) = 0.08, axles load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_5_icr0.1_axles:
        label: "ICR(m2) = 0.1, axles load"
        thesis: {table: "3.5", figures: "3.4(a), 3.13(b), 3.7", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m2: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.01_axles:
        label: "ICR(m_v) = 0.01, axles load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.02_axles:
        label: "ICR(m_v) = 0.02, axles load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.04_axles:
        label: "ICR(m_v) = 0.04, axles load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.05_axles:
        label: "ICR(m_v) = 0.05, axles load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.08_axles:
        label: "ICR(m_v) = 0.08, axles load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_6_icr0.1_axles:
        label: "ICR(m_v) = 0.1, axles load"
        thesis: {table: "3.6", figures: "3.4(a), 3.13(c), 3.8", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m_v: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.01_axles:
        label: "ICR(rho) = 0.01, axles load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.02_axles:
        label: "ICR(rho) = 0.02, axles load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.04_axles:
        label: "ICR(rho) = 0.04, axles load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.05_axles:
        label: "ICR(rho) = 0.05, axles load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.08_axles:
        label: "ICR(rho) = 0.08, axles load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_7_icr0.1_axles:
        label: "ICR(rho) = 0.1, axles load"
        thesis: {table: "3.7", figures: "3.4(b), 3.13(d), 3.9", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {rho: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.01_axles:
        label: "ICR(E) = 0.01, axles load"
        thesis: {table: "3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.02_axles:
        label: "ICR(E) = 0.02, axles load"
        thesis: {table: "3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.04_axles:
        label: "ICR(E) = 0.04, axles load"
        thesis: {table: "3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.05_axles:
        label: "ICR(E) = 0.05, axles load"
        thesis: {table: "3.3, 3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.05}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.08_axles:
        label: "ICR(E) = 0.08, axles load"
        thesis: {table: "3.3, 3.8", figures: "3.4(b), 3.13(e)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.08}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      table3_8_icr0.1_axles:
        label: "ICR(E) = 0.1, axles load"
        thesis: {table: "3.3, 3.8", figures: "3.4(b), 3.13(e), 3.10", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {E: {icr: 0.1}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.01_axles:
        label: "ICR(I) = 0.01, axles load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.02_axles:
        label: "ICR(I) = 0.02, axles load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.04_axles:
        label: "ICR(I) = 0.04, axles load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.05_axles:
        label: "ICR(I) = 0.05, axles load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.08_axles:
        label: "ICR(I) = 0.08, axles load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_9_icr0.1_axles:
        label: "ICR(I) = 0.1, axles load"
        thesis: {table: "3.9", figures: "3.4(b), 3.13(f), 3.11", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {I: {icr: 0.1}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.01_axles:
        label: "ICR(all six) = 0.01, axles load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.01}, m2: {icr: 0.01}, m_v: {icr: 0.01}, rho: {icr: 0.01}, E: {icr: 0.01}, I: {icr: 0.01}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.02_axles:
        label: "ICR(all six) = 0.02, axles load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.02}, m2: {icr: 0.02}, m_v: {icr: 0.02}, rho: {icr: 0.02}, E: {icr: 0.02}, I: {icr: 0.02}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.04_axles:
        label: "ICR(all six) = 0.04, axles load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.04}, m2: {icr: 0.04}, m_v: {icr: 0.04}, rho: {icr: 0.04}, E: {icr: 0.04}, I: {icr: 0.04}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.05_axles:
        label: "ICR(all six) = 0.05, axles load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.05}, m2: {icr: 0.05}, m_v: {icr: 0.05}, rho: {icr: 0.05}, E: {icr: 0.05}, I: {icr: 0.05}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.08_axles:
        label: "ICR(all six) = 0.08, axles load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g)", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.08}, m2: {icr: 0.08}, m_v: {icr: 0.08}, rho: {icr: 0.08}, E: {icr: 0.08}, I: {icr: 0.08}}
        methods: [iam, vertex, lhnpso]
        samples: {pso_particles: 50, pso_iterations: 200}
      table3_10_icr0.1_axles:
        label: "ICR(all six) = 0.1, axles load"
        thesis: {table: "3.10", figures: "3.5, 3.13(g), 3.12", parameters: "Table 3.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}, rho: {icr: 0.1}, E: {icr: 0.1}, I: {icr: 0.1}}
        methods: [iam, vertex, lhnpso, mcsm_interval]
        samples: {mc: 10000, pso_particles: 50, pso_iterations: 200}
  chapter4:
    description: >-
      Hybrid probabilistic-interval dynamic analysis of VBI (thesis Chapter 4): half car
      of Table 4.1, rho, E, I Gaussian (COV), m1, m2, m_v interval (ICR); RIMM and
      optimised bounds vs the hybrid simulation method (HSM, outer x inner MC).
    shards: 1  # HSM outer loop of each case split into this many jobs, merged exactly
    cases:
      # Table 4.1 data (= Table 3.2), zeta = 0.05 (Section 4.5). ICR = half-width / midpoint
      # (the upper/lower ratio 1.5 of Table 4.2 at ICR 0.2). contact single_point reproduces
      # the thesis (Eq 4.11); table4_2_axles is the Table 4.2 case with two axle loads.
      fig4_2a:
        label: "COV(rho, E, I) = 0.05, ICR = 0, v = 5 m/s"
        thesis: {figures: "4.2(a)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.0}, m2: {icr: 0.0}, m_v: {icr: 0.0}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_2b:
        label: "ICR(m1) = 0.2, COV(rho, E, I) = 0.05, v = 5 m/s"
        thesis: {figures: "4.2(b)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_2c:
        label: "ICR(m2) = 0.2, COV(rho, E, I) = 0.05, v = 5 m/s"
        thesis: {figures: "4.2(c)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m2: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_2d:
        label: "ICR(m_v) = 0.2, COV(rho, E, I) = 0.05, v = 5 m/s"
        thesis: {figures: "4.2(d)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      table4_2:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "4.2, 4.3", figures: "4.2(e), 4.3(e)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000, pso_particles: 50, pso_iterations: 200}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      fig4_2f:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s"
        thesis: {figures: "4.2(f), 4.3(f)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_2g:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 10 m/s"
        thesis: {figures: "4.2(g), 4.3(g)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_2h:
        label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {figures: "4.2(h), 4.3(h)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      # Fig 4.3(a)-(d): COV(rho^R, E^R, I^R) as captioned (a zero COV: the parameter is
      # left out of `random`, or given cov 0 where all three are zero)
      fig4_3a:
        label: "COV(rho, E, I) = 0, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {figures: "4.3(a)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.0}, E: {cov: 0.0}, I: {cov: 0.0}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_3b:
        label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {figures: "4.3(b)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {E: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_3c:
        label: "COV(I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {figures: "4.3(c)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      fig4_3d:
        label: "COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {figures: "4.3(d)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000}
      table4_2_axles:
        label: "Table 4.2 case with contact: axles"
        thesis: {table: "4.2, 4.3 (beside)", parameters: "Table 4.1"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, rimm, rimm_opt, hsm]
        samples: {hsm_outer: 10000, hsm_inner: 10000, pso_particles: 50, pso_iterations: 200}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
  chapter5:
    description: >-
      Hybrid random-interval dynamic analysis of VBI on a finite-element bridge (thesis
      Chapter 5): half car (Table 5.1 with I_v, a1, a2, S of Table 3.2) on a 50-element
      Hermite beam (Table 5.2, 10 retained modes), fully coupled Newmark solver, smooth road;
      rho, E, I Gaussian (COV), m1, m2, m_v interval (ICR); RIPM (first order, the thesis),
      RIPM2 (second order, ours) and the hybrid simulation (HSM).
    shards: 2  # HSM outer loop of each case split into this many jobs, merged exactly
    cases:
      # Table 5.1 (whose labels swap 'sprung' and 'unsprung': m1, m2 are the axle masses,
      # m_v the body) with I_v, a1, a2, S of Table 3.2; Table 5.2 bridge, rho the mass per
      # unit length (kg/m). zeta = 0.05 in every mode (modal damping, Section 5.5); the
      # thesis gives no time step: dt = 0.001 s as in Chapters 2-4. Smooth road (the thesis
      # leaves roughness out of Chapter 5; a rough two-axle case is commented at the end).
      # contact single_point (the whole weight at x = v t) reproduces the thesis (Table 5.3
      # is Table 4.2's single-point result); the *_axles twins of the table cases are the
      # real two-axle coupled model, shown beside it in every table.
      # Methods: deterministic, ripm (first order, Eq 5.48), hsm; every ripm case also
      # gets ripm2.nc (second order, vertex extremes: ours; also a method name of its own).
      # HSM sizes (measured here: ~1.15 ms per single-point and ~4.2 ms per two-axle
      # coupled FE run, batch 1000, one core): table cases 24 outer (8 vertices + 16
      # interior) x 2000 inner; figure-only cases 16 x 500; two-axle twins 8 (the
      # vertices) x 500.
      # Thesis scale for a table case is hsm_outer: 208 (8 + 200), hsm_inner: 2000,
      # ~8 min per case here (single point): raise them and `shards` on a cluster.
      # Fig 5.2: 'all parameters random' (ICR = 0): the mean is a single curve
      fig5_2:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0, v = 5 m/s"
        thesis: {figures: "5.2", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.0}, m2: {icr: 0.0}, m_v: {icr: 0.0}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_3:
        label: "COV(rho, E, I) = 0.05, ICR(m1) = 0.1, v = 5 m/s"
        thesis: {figures: "5.3", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_4:
        label: "COV(rho, E, I) = 0.05, ICR(m2) = 0.1, v = 5 m/s"
        thesis: {figures: "5.4", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m2: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_5:
        label: "COV(rho, E, I) = 0.05, ICR(m_v) = 0.1, v = 5 m/s"
        thesis: {figures: "5.5", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m_v: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_6:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 10 m/s"
        thesis: {figures: "5.6", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 10.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_9:
        label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s"
        thesis: {figures: "5.9", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.05}}
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_11:
        label: "COV(I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {figures: "5.11", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_15:
        label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.1, v = 5 m/s"
        thesis: {figures: "5.15", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}}
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      fig5_17:
        label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 10 m/s"
        thesis: {figures: "5.17", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 10.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 16, hsm_inner: 500}
      # Table 5.3 (mean bounds) as captioned, COV(E) = 0.05 (the text says COV(all)); also Fig 5.10
      table5_3:
        label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "5.3", figures: "5.10", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      # Table 5.4 as captioned (COV(E) = 0.05, v = 10 m/s: the 0.5 s time step)
      table5_4:
        label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 10 m/s"
        thesis: {table: "5.4", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 10.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
      table5_5:
        label: "COV(E) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "5.5", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_6:
        label: "COV(I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "5.6", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {I: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_7:
        label: "COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "5.7", figures: "5.12", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_8:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "5.8", figures: "5.7, 5.14", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_9:
        label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s"
        thesis: {table: "5.9", figures: "5.8, 5.16", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_10:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s"
        thesis: {table: "5.10", figures: "5.13", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: single_point, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 24, hsm_inner: 2000}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_3_axles:
        label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, two-axle contact"
        thesis: {table: "5.3 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_4_axles:
        label: "COV(E) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 10 m/s, two-axle contact"
        thesis: {table: "5.4 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 10.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
      table5_5_axles:
        label: "COV(E) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, two-axle contact"
        thesis: {table: "5.5 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {E: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_6_axles:
        label: "COV(I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, two-axle contact"
        thesis: {table: "5.6 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {I: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_7_axles:
        label: "COV(rho) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, two-axle contact"
        thesis: {table: "5.7 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_8_axles:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, two-axle contact"
        thesis: {table: "5.8 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_9_axles:
        label: "COV(rho, E, I) = 0.02, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, two-axle contact"
        thesis: {table: "5.9 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.02}, E: {cov: 0.02}, I: {cov: 0.02}}
        interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      table5_10_axles:
        label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.1, v = 5 m/s, two-axle contact"
        thesis: {table: "5.10 (beside, two-axle contact)", parameters: "Tables 5.1, 5.2"}
        vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
        bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
        road: null
        speed: 5.0
        x: 20.0
        solver: coupled
        dt: 0.001
        random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        interval: {m1: {icr: 0.1}, m2: {icr: 0.1}, m_v: {icr: 0.1}}
        methods: [deterministic, ripm, hsm]
        samples: {hsm_outer: 8, hsm_inner: 500}
        times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      # -- option: a rough road (Eq 2.2, the thesis's A_r of Chapter 2) under the two-axle
      #    coupled model (single_point contact has no tyres, so it ignores the road).
      #    Uncomment to add it; it builds results/chapter5/rough_axles/*.nc (no figure).
      # BEGIN optional rough case
      # rough_axles:
      #   label: "COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s, rough road, two-axle contact"
      #   thesis: {parameters: "Tables 5.1, 5.2; road of Section 2.5.2.2"}
      #   vehicle: {model: half_car, contact: axles, m1: 1000.0, m2: 1500.0, m_v: 17800.0, I_v: 1.5e5, k_s1: 2.5e6, k_s2: 4.2e6, k_t1: 5.2e6, k_t2: 7.2e6, c_s1: 9000.0, c_s2: 9600.0, c_t1: 920.0, c_t2: 960.0, a1: 0.52, a2: 0.48, S: 4.27}
      #   bridge: {L: 40.0, E: 3.3e10, I: 0.16, rho: 7800.0, zeta: 0.05, n_modes: 10, n_elements: 50}
      #   road: {A_r: 2.0e-6, n_harmonics: 200}
      #   speed: 5.0
      #   x: 20.0
      #   solver: coupled
      #   dt: 0.001
      #   random: {rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
      #   interval: {m1: {icr: 0.2}, m2: {icr: 0.2}, m_v: {icr: 0.2}}
      #   methods: [deterministic, ripm, hsm]
      #   samples: {hsm_outer: 8, hsm_inner: 500}
      #   times: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
      # END optional rough case
