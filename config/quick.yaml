# Quick configuration for tests and CI: the same cases and keys as config/config.yaml
# (so that `--configfile config/quick.yaml` fully overrides it), with 200 MC samples,
# dt = 0.01 s, 5 modes and 50 road harmonics. Not for comparing with the thesis.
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
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic]
      fig2_4:
        label: "Sprung mass, v = 10 m/s"
        thesis: {figures: "2.4", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic]
      fig2_5:
        label: "Sprung mass, v = 10 m/s, COV(m_v) = 0.1"
        thesis: {figures: "2.5", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_v: {cov: 0.1}}
        samples: {mc: 200}
        sampler: mc
      fig2_6:
        label: "Sprung mass, v = 10 m/s, COV(rho) = 0.1"
        thesis: {figures: "2.6", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {rho: {cov: 0.1}}
        samples: {mc: 200}
        sampler: mc
      fig2_7:
        label: "Sprung mass, v = 10 m/s, COV(E) = 0.1"
        thesis: {figures: "2.7", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.1}}
        samples: {mc: 200}
        sampler: mc
      fig2_8:
        label: "Sprung mass, v = 10 m/s, COV(I) = 0.1"
        thesis: {figures: "2.8", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {I: {cov: 0.1}}
        samples: {mc: 200}
        sampler: mc
      fig2_9:
        label: "Sprung mass, v = 10 m/s, COV(all) = 0.1"
        thesis: {figures: "2.9", parameters: "Table 2.1"}
        vehicle: {model: sprung_mass, m_v: 1500.0, k_v: 5.5e5}
        bridge: {L: 40.0, E: 2.3e10, I: 0.16, rho: 5000.0, zeta: 0.0, n_modes: 5}
        road: null
        speed: 10.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_v: {cov: 0.1}, rho: {cov: 0.1}, E: {cov: 0.1}, I: {cov: 0.1}}
        samples: {mc: 200}
        sampler: mc
      # -- Example 2 (Section 2.5.2.1): quarter car, Tables 2.2/2.3, smooth road.
      #    k_s = 1.8e5 N/m: Table 2.3 prints 1.8 x 10^(7/2).
      fig2_10:
        label: "Quarter car, v = 5 m/s"
        thesis: {figures: "2.10", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic]
      fig2_11:
        label: "Quarter car, v = 20 m/s"
        thesis: {figures: "2.11", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 20.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic]
      #    Tables 2.4-2.10 (v = 5 m/s). 'm1'/'m2' of Tables 2.4/2.5 read as m_u/m_s (ERRATA).
      table2_4:
        label: "Quarter car, v = 5 m/s, COV(m_u) = 0.05"
        thesis: {table: "2.4", figures: "2.12(b)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_u: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      table2_5:
        label: "Quarter car, v = 5 m/s, COV(m_s) = 0.05"
        thesis: {table: "2.5", figures: "2.12(a)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_s: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      table2_6:
        label: "Quarter car, v = 5 m/s, COV(E) = 0.05"
        thesis: {table: "2.6", figures: "2.12(d)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      table2_7:
        label: "Quarter car, v = 5 m/s, COV(rho) = 0.05"
        thesis: {table: "2.7", figures: "2.12(c)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {rho: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      table2_8:
        label: "Quarter car, v = 5 m/s, COV(I) = 0.05"
        thesis: {table: "2.8", figures: "2.12(e)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {I: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      table2_9:
        label: "Quarter car, v = 5 m/s, COV(all) = 0.05"
        thesis: {table: "2.9", figures: "2.12(f)", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_s: {cov: 0.05}, m_u: {cov: 0.05}, rho: {cov: 0.05}, E: {cov: 0.05}, I: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      table2_10:
        label: "Quarter car, v = 5 m/s, COV(all) = 0.1"
        thesis: {table: "2.10", figures: "2.13, 2.14", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {m_s: {cov: 0.1}, m_u: {cov: 0.1}, rho: {cov: 0.1}, E: {cov: 0.1}, I: {cov: 0.1}}
        samples: {mc: 200}
        sampler: mc
      # -- Section 2.5.2.2: road roughness, Eq 2.2 with A_r = 2e-6. Fig 2.17 at v = 20 m/s as its
      #    caption prints; Fig 2.18 (speed not stated) from the v = 5 m/s cases of Fig 2.16.
      fig2_15:
        label: "Quarter car, rough road, v = 5 m/s"
        thesis: {figures: "2.15", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: {A_r: 2.0e-6, n_harmonics: 50}
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic]
      fig2_16_smooth:
        label: "Quarter car, smooth road, v = 5 m/s, COV = 0.05"
        thesis: {figures: "2.16, 2.18", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      fig2_16_rough:
        label: "Quarter car, rough road, v = 5 m/s, COV = 0.05"
        thesis: {figures: "2.16, 2.18", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: {A_r: 2.0e-6, n_harmonics: 50}
        speed: 5.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      fig2_17_smooth:
        label: "Quarter car, smooth road, v = 20 m/s, COV = 0.05"
        thesis: {figures: "2.17", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: null
        speed: 20.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
      fig2_17_rough:
        label: "Quarter car, rough road, v = 20 m/s, COV = 0.05"
        thesis: {figures: "2.17", parameters: "Tables 2.2, 2.3"}
        vehicle: {model: quarter_car, m_s: 1600.0, m_u: 160.0, k_s: 1.8e5, c_s: 960.0, k_t: 7.2e7, c_t: 960.0}
        bridge: {L: 40.0, E: 3.2e10, I: 0.15, rho: 5200.0, zeta: 0.05, n_modes: 5}
        road: {A_r: 2.0e-6, n_harmonics: 50}
        speed: 20.0
        x: 20.0
        solver: decoupled
        dt: 0.01
        methods: [deterministic, rvfmm, rvfmm2, mcsm]
        random: {E: {cov: 0.05}, rho: {cov: 0.05}, I: {cov: 0.05}, m_s: {cov: 0.05}, m_u: {cov: 0.05}, k_t: {cov: 0.05}, c_t: {cov: 0.05}}
        samples: {mc: 200}
        sampler: mc
  # chapter3: ...   (Chapters 3-5 add their sections here)
