"""Finite-element bridge of Chapter 5 (vbi.fe) against closed forms and the analytic beam."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from vbi import fe
from vbi.bridge import ModalBeam, static_deflection

BRIDGE = dict(L=40.0, E=3.3e10, I=0.16, rho=7800.0, zeta=0.05)  # Table 5.2
HALF_CAR = dict(m1=1000.0, m2=1500.0, m_v=17800.0, I_v=1.5e5, k_s1=2.5e6, k_s2=4.2e6,
                k_t1=5.2e6, k_t2=7.2e6, c_s1=9000.0, c_s2=9600.0, c_t1=920.0, c_t2=960.0,
                a1=0.52, a2=0.48, S=4.27)  # Table 5.1 / 3.2
L, E, I, RHO = (BRIDGE[k] for k in ("L", "E", "I", "rho"))
J = np.arange(1, 11)


def exact_omega(j, L=L, E=E, I=I, rho=RHO):
    return (j * np.pi / L) ** 2 * np.sqrt(E * I / rho)


# ---------------------------------------------------------------------------------------------
# elements, assembly, frequencies
# ---------------------------------------------------------------------------------------------
def test_element_matrices_rigid_body_and_total_mass():
    h = 0.8
    k, m = fe.element_matrices(h, EI=E * I, rho=RHO)
    translation = np.array([1.0, 0.0, 1.0, 0.0])
    rotation = np.array([0.0, 1.0, h, 1.0])  # w = x, theta = 1
    assert_allclose(k @ translation, 0.0, atol=1e-6 * np.abs(k).max())
    assert_allclose(k @ rotation, 0.0, atol=1e-6 * np.abs(k).max())
    assert_allclose(translation @ m @ translation, RHO * h, rtol=1e-14)
    K, M = fe.beam_matrices(L, E, I, RHO, 50)
    ones = np.zeros(K.shape[0])
    ones[0::2] = 1.0
    assert_allclose(ones @ M @ ones, RHO * L, rtol=1e-13)  # total mass of the span
    assert_allclose(K, K.T)
    assert_allclose(M, M.T)


def test_frequencies_converge_at_rate_h4():
    ns = [4, 8, 16, 32]
    err = np.array([fe.FEBasis(3, n).omega(BRIDGE)[0] / exact_omega(J[:3]) - 1 for n in ns])
    assert np.all(err > 0)  # Rayleigh-Ritz with consistent mass: upper bounds
    rate = np.log2(err[:-1] / err[1:])  # (3 pairs, 3 modes)
    assert_allclose(rate, 4.0, atol=0.2)
    assert_allclose(rate[-1], 4.0, atol=0.05)


def test_first_ten_frequencies_with_50_elements():
    w = fe.FEBasis(10, 50).omega(BRIDGE)[0]
    rel = w / exact_omega(J) - 1
    assert np.all(rel > 0)
    assert np.all(rel < 1.1e-4)  # stated tolerance: mode 10 is 1.07e-4 high
    assert rel[0] < 1.2e-8  # mode 1: 1.08e-8
    assert np.all(np.diff(rel) > 0)


def test_eigen_solution_scaling_matches_direct_assembly():
    # the cached unit solution scaled by sqrt(EI/rho)/L^2 and rho L equals a direct solve
    from scipy.linalg import eigh

    p = dict(L=33.0, E=2.1e11, I=0.05, rho=5200.0, zeta=0.02)
    b = fe.FEBasis(6, 20)
    K, M = fe.beam_matrices(p["L"], p["E"], p["I"], p["rho"], 20)
    free = fe.simply_supported_dofs(20)
    lam = eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], eigvals_only=True)[:6]
    assert_allclose(b.omega(p)[0], np.sqrt(lam), rtol=1e-10)
    V = b.mode_vectors(p["L"])
    assert_allclose(V.T @ K @ V, np.diag(b.modal_mass(p)[0] * b.omega(p)[0] ** 2),
                    rtol=1e-9, atol=1e-9 * np.abs(K).max())
    # batches of E, I, rho cost nothing extra and equal per-sample evaluation
    Eb = np.array([3.0e10, 3.3e10, 3.6e10])
    rb = np.array([7000.0, 7800.0, 8600.0])
    pb = dict(BRIDGE, E=Eb, rho=rb)
    w = fe.FEBasis(10).omega(pb)
    m = fe.FEBasis(10).modal_mass(pb)
    for i in range(3):
        pi = dict(BRIDGE, E=Eb[i], rho=rb[i])
        assert_allclose(w[i], fe.FEBasis(10).omega(pi)[0], rtol=1e-15)
        assert_allclose(m[i], fe.FEBasis(10).modal_mass(pi)[0], rtol=1e-15)
    assert w.shape == m.shape == (3, 10)


# ---------------------------------------------------------------------------------------------
# statics
# ---------------------------------------------------------------------------------------------
def test_equivalent_nodal_loads_are_statically_equivalent():
    n, P = 10, 1.0e5
    xn = np.linspace(0.0, L, n + 1)
    for a in (0.0, 7.3, 12.0, 20.0, 39.99, L):
        f = fe.equivalent_nodal_loads(P, a, L, n)
        assert_allclose(f[0::2].sum(), P, rtol=1e-14)  # resultant
        assert_allclose(f[0::2] @ xn + f[1::2].sum(), P * a, rtol=1e-13, atol=1e-9)  # moment
    f = fe.equivalent_nodal_loads(P, 12.0, L, n)  # a node: all of it on one w DOF
    expected = np.zeros(2 * (n + 1))
    expected[6] = P
    assert_allclose(f, expected, atol=1e-9)
    assert_array_equal(fe.equivalent_nodal_loads(P, -1.0, L, n), 0.0)
    assert fe.equivalent_nodal_loads(P, np.array([1.0, 2.0]), L, n).shape == (2, 22)


def test_static_midspan_point_load_exact():
    P = 1.0e5
    x = np.linspace(0.0, L, 81)
    w = fe.static_deflection_fe(P, L / 2, x, L, E, I, n_elements=50)
    assert_allclose(w[40], P * L**3 / (48 * E * I), rtol=1e-9)
    # a nodal load: the exact deflection is cubic between nodes, so exact everywhere
    assert_allclose(w, static_deflection(P, L / 2, x, L, E, I), rtol=1e-9, atol=1e-15)


def test_static_off_node_load_matches_influence_line():
    P, n = 1.0e5, 50
    h = L / n
    a = 13.3  # inside element 16, [12.8, 13.6]
    nodes = np.linspace(0.0, L, n + 1)
    exact = static_deflection(P, a, nodes, L, E, I)
    assert_allclose(fe.static_deflection_fe(P, a, nodes, L, E, I, n), exact, rtol=1e-9,
                    atol=1e-15)  # nodally exact for any load position
    x = np.linspace(0.0, L, 1001)
    outside = np.abs(x - a) > h
    w = fe.static_deflection_fe(P, a, x, L, E, I, n)
    ex = static_deflection(P, a, x, L, E, I)
    assert_allclose(w[outside], ex[outside], rtol=1e-9, atol=1e-15)  # cubic there: exact
    err = [np.abs(fe.static_deflection_fe(P, a, a, L, E, I, m) - static_deflection(
        P, a, a, L, E, I)) for m in (10, 20, 40)]  # at the load, inside its element
    assert err[0] < 1e-3 * ex.max()
    assert err[1] < err[0] and err[2] < err[1]


def test_modal_expansion_of_static_deflection_converges():
    P, n, a = 1.0e5, 50, 13.3
    x = np.linspace(0.0, L, 161)[None]
    exact = static_deflection(P, a, x[0], L, E, I)

    def expansion(nm):
        b = fe.FEBasis(nm, n)
        phi_x = b.shapes(x, BRIDGE)[0]  # (nx, nm)
        phi_a = b.shapes(np.array([[a]]), BRIDGE)[0, 0]
        k = b.modal_mass(BRIDGE)[0] * b.omega(BRIDGE)[0] ** 2
        return phi_x @ (P * phi_a / k)

    err = [np.abs(expansion(nm) - exact).max() / exact.max() for nm in (1, 3, 9, 27)]
    assert err[0] < 0.1  # one mode: 6.4 %
    assert all(e1 < e0 / 5 for e0, e1 in zip(err, err[1:], strict=False))
    # all 2 n modes span the FE space: the expansion is the FE static solution itself
    fe_static = fe.static_deflection_fe(P, a, x[0], L, E, I, n)
    assert_allclose(expansion(2 * n), fe_static, rtol=1e-8, atol=1e-10 * exact.max())


# ---------------------------------------------------------------------------------------------
# mode shapes
# ---------------------------------------------------------------------------------------------
def test_mode_shapes_and_slopes_at_nodes_match_sine():
    b = fe.FEBasis(10, 50)
    x = np.linspace(0.0, L, 51)[None]
    sine = np.sin(J * np.pi * x[..., None] / L)[0]
    k = J * np.pi / L
    phi, dphi = b.shapes(x, BRIDGE)[0], b.slopes(x, BRIDGE)[0]
    # nodal deflections of a uniform FE beam are exactly proportional to sin(j pi x_k / L)
    scale = (phi * sine).sum(0) / (sine * sine).sum(0)
    assert_allclose(phi, scale * sine, atol=1e-9)
    assert np.all(np.abs(scale - 1) < 5e-4)  # only the max-|phi| normalisation differs
    assert_allclose(phi, sine, atol=5e-4)
    assert_allclose(dphi / k, np.cos(k * x[0, :, None]), atol=5e-4)
    # and the error shrinks with the mesh (mode 10)
    b2 = fe.FEBasis(10, 100)
    x2 = np.linspace(0.0, L, 101)[None]
    e2 = np.abs(b2.shapes(x2, BRIDGE)[0, :, 9] - np.sin(10 * np.pi * x2[0] / L)).max()
    assert e2 < np.abs(phi[:, 9] - sine[:, 9]).max() / 10


def test_mode_shape_normalisation_and_sign():
    b = fe.FEBasis(10, 50)
    x = np.linspace(0.0, L, 20001)[None]
    phi = b.shapes(x, BRIDGE)[0]
    assert_allclose(np.abs(phi).max(0), 1.0, atol=1e-8)  # max |phi_j| = 1 (exact cubic max)
    assert np.all(np.abs(phi) <= 1.0 + 1e-12)
    first = x[0, np.argmin(np.abs(x[0, :, None] - L / (2 * J)), axis=0)]  # L / (2 j)
    assert np.all(b.shapes(first[None], BRIDGE)[0].diagonal() > 0.999)  # same sign as sine
    assert np.all(b.slopes(np.zeros((1, 1)), BRIDGE)[0, 0] > 0)


def test_orthogonality_and_modal_mass():
    b = fe.FEBasis(10, 50)
    K, M = fe.beam_matrices(L, E, I, RHO, 50)
    V = b.mode_vectors(L)
    m = b.modal_mass(BRIDGE)[0]
    Mm = V.T @ M @ V
    assert_allclose(Mm, np.diag(m), atol=1e-9 * m.max())
    assert_allclose(V.T @ K @ V, np.diag(m * b.omega(BRIDGE)[0] ** 2),
                    atol=1e-9 * (m * b.omega(BRIDGE)[0] ** 2).max())
    assert_allclose(m, RHO * L / 2, rtol=4e-4)
    assert_allclose(m[:2], RHO * L / 2, rtol=1e-6)


def test_shapes_batch_off_span_and_slope_consistency():
    b = fe.FEBasis(10, 50)
    pb = dict(BRIDGE, L=np.array([40.0, 30.0]))
    x = np.array([[-1.0, 0.0, 10.0, 40.0, 41.0], [-1.0, 0.0, 10.0, 30.0, 41.0]])
    phi = b.shapes(x, pb)
    assert phi.shape == (2, 5, 10)
    assert_array_equal(phi[:, [0, 4]], 0.0)
    assert_allclose(phi[:, [1, 3]], 0.0, atol=1e-12)  # supports
    assert_array_equal(b.slopes(x, pb)[:, [0, 4]], 0.0)
    # a span of 30 m: phi(x; 30) = phi(x 40/30; 40) (shapes depend on x / L only)
    assert_allclose(phi[1, 2], b.shapes(np.array([[10.0 * 40 / 30]]), BRIDGE)[0, 0])
    # a common span given as a batch array with x of leading length 1
    pc = dict(BRIDGE, L=np.full(3, 40.0), E=np.array([3.0e10, 3.3e10, 3.6e10]))
    assert b.shapes(np.array([[5.0, 10.0]]), pc).shape == (1, 2, 10)
    # slopes are the derivative of the shapes (central differences, mid-element points)
    xs = np.linspace(0.3, 39.7, 50)[None]
    d = 1e-5
    fd = (b.shapes(xs + d, BRIDGE) - b.shapes(xs - d, BRIDGE)) / (2 * d)
    assert_allclose(b.slopes(xs, BRIDGE), fd, atol=1e-7)


def test_satisfies_modal_basis_protocol():
    coupled = pytest.importorskip("vbi.solvers.coupled")
    assert isinstance(fe.FEBasis(), coupled.ModalBasis)
    assert coupled.as_basis(fe.FEBasis()) is not None


# ---------------------------------------------------------------------------------------------
# damping and analytic derivatives
# ---------------------------------------------------------------------------------------------
def test_rayleigh_damping_fixed_at_nominal():
    b = fe.FEBasis(10, 50, damping="rayleigh", nominal=BRIDGE)
    zeta = b.damping_ratio(BRIDGE)[0]
    assert_allclose(zeta[:2], 0.05, rtol=1e-12)
    assert np.all(np.diff(zeta[1:]) > 0)  # stiffness-proportional part grows with w
    # C = a0 M + a1 K is diagonalised by the FE modes with 2 zeta_j w_j m_j
    K, M = fe.beam_matrices(L, E, I, RHO, 50)
    V = b.mode_vectors(L)
    m, w = b.modal_mass(BRIDGE)[0], b.omega(BRIDGE)[0]
    C = V.T @ (b.a0 * M + b.a1 * K) @ V
    assert_allclose(C, np.diag(2 * zeta * w * m), atol=1e-9 * np.abs(C).max())
    # a sample with another E keeps the nominal a0, a1 (not re-tuned): zeta_1 moves
    z1 = b.damping_ratio(dict(BRIDGE, E=1.2 * E))[0, 0]
    w1 = w[0] * np.sqrt(1.2)
    assert_allclose(z1, b.a0 / (2 * w1) + b.a1 * w1 / 2, rtol=1e-14)
    assert abs(z1 - 0.05) > 1e-3
    # the modal default ignores everything but zeta
    assert_allclose(fe.FEBasis(10).damping_ratio(dict(BRIDGE, zeta=0.03)), 0.03)
    a0, a1 = fe.rayleigh_coefficients(2.0, 7.0, 0.02, 0.04)
    assert_allclose([a0 / 4 + a1, a0 / 14 + a1 * 3.5], [0.02, 0.04])


@pytest.mark.parametrize("damping", ["modal", "rayleigh"])
def test_analytic_derivatives_match_complex_step(damping):
    b = fe.FEBasis(10, 50, damping=damping, nominal=BRIDGE)
    p = dict(BRIDGE, E=np.array([3.0e10, 3.5e10]))
    for name in ("E", "I", "rho", "zeta"):
        base = np.atleast_1d(np.asarray(p[name], dtype=float))
        h = 1e-20 * base
        pc = {k: np.asarray(v, dtype=complex) for k, v in p.items()}
        pc[name] = base + 1j * h
        cs = [np.imag(f(pc)) / h[:, None] for f in (b.modal_mass, b.omega, b.damping_ratio)]
        for got, want in zip(b.derivatives(p, name), cs, strict=True):
            assert_allclose(np.broadcast_to(got, (2, 10)), np.broadcast_to(want, (2, 10)),
                            rtol=1e-12, atol=1e-300)


def test_bad_input_fails_early():
    with pytest.raises(ValueError, match="n_modes"):
        fe.FEBasis(n_modes=21, n_elements=10)
    with pytest.raises(ValueError, match="damping"):
        fe.FEBasis(damping="viscous")
    with pytest.raises(ValueError, match="nominal"):
        fe.FEBasis(damping="rayleigh")
    with pytest.raises(ValueError, match="n_elements"):
        fe.FEBasis(n_elements=0)
    with pytest.raises(ValueError, match=r"bridge\.E"):
        fe.FEBasis().omega(dict(BRIDGE, E=-1.0))
    with pytest.raises(KeyError, match="rho"):
        fe.FEBasis().modal_mass({"L": 40.0})
    with pytest.raises(ValueError, match=r"bridge\.zeta"):
        fe.FEBasis().damping_ratio(dict(BRIDGE, zeta=1.5))


# ---------------------------------------------------------------------------------------------
# with the coupled solver
# ---------------------------------------------------------------------------------------------
def _grid(v, dt, max_offset=0.0):
    from vbi.solvers.decoupled import time_grid

    return time_grid(L, v, dt, max_offset)


def test_fe_moving_force_matches_analytic_modal_solution():
    coupled = pytest.importorskip("vbi.solvers.coupled")
    from vbi.solvers.decoupled import unit_load_responses
    from vbi.vehicles import get_vehicle

    veh, v, x, m_v = get_vehicle("moving_force"), 5.0, L / 2, 17800.0
    p = dict(BRIDGE, m_v=m_v)
    basis = fe.FEBasis(10, 50)
    errs = []
    for dt in (0.04, 0.02, 0.01):
        t = _grid(v, dt)
        W = coupled.simulate(basis, p, veh, v, x, t).deflection[0]
        exact = m_v * 9.81 * unit_load_responses(ModalBeam(10), L, E, I, RHO, 0.05, [0.0], v, x,
                                                 t)[0, 0]
        errs.append(np.abs(W - exact).max() / np.abs(exact).max())
        W_an = coupled.simulate(ModalBeam(10), p, veh, v, x, t).deflection[0]
        assert np.abs(W - W_an).max() < 1e-6 * np.abs(exact).max()  # the FE part of the error
    ratio = np.array(errs[:-1]) / np.array(errs[1:])
    assert_allclose(ratio, 4.0, rtol=0.1)  # Newmark average acceleration: O(dt^2)
    assert errs[-1] < 2e-4


def test_fe_half_car_matches_half_car_on_analytic_beam():
    coupled = pytest.importorskip("vbi.solvers.coupled")
    from vbi.vehicles import get_vehicle

    veh, v = get_vehicle("half_car"), 5.0
    p = dict(BRIDGE, **HALF_CAR)
    t = _grid(v, 0.01, HALF_CAR["S"])
    r_fe = coupled.simulate(fe.FEBasis(10, 50), p, veh, v, L / 2, t)
    r_an = coupled.simulate(ModalBeam(10), p, veh, v, L / 2, t)
    scale = np.abs(r_an.deflection).max()
    assert 0.04 < scale < 0.06
    assert_allclose(r_fe.deflection, r_an.deflection, atol=1e-6 * scale)
    assert_allclose(r_fe.contact_force, r_an.contact_force,
                    atol=1e-6 * np.abs(r_an.contact_force).max())
    assert_allclose(r_fe.vehicle, r_an.vehicle, atol=1e-6 * np.abs(r_an.vehicle).max())


def test_fe_half_car_converges_in_retained_modes():
    coupled = pytest.importorskip("vbi.solvers.coupled")
    from vbi.vehicles import get_vehicle

    veh, v = get_vehicle("half_car"), 5.0
    p = dict(BRIDGE, **HALF_CAR)
    t = _grid(v, 0.01, HALF_CAR["S"])
    W = [coupled.simulate(fe.FEBasis(nm, 50), p, veh, v, L / 2, t).deflection[0]
         for nm in (1, 3, 5, 9, 17)]
    scale = np.abs(W[-1]).max()
    change = [np.abs(b - a).max() / scale for a, b in zip(W, W[1:], strict=False)]
    assert np.all(np.diff(change) < 0)  # each refinement changes the response less
    assert change[0] > 1e-3 and change[-1] < 1e-4


def test_fe_coupled_batch_and_ddm_sensitivities():
    coupled = pytest.importorskip("vbi.solvers.coupled")
    from vbi.vehicles import get_vehicle

    veh, v = get_vehicle("half_car"), 5.0
    t = _grid(v, 0.02, HALF_CAR["S"])
    for damping in ("modal", "rayleigh"):
        basis = fe.FEBasis(5, 50, damping=damping, nominal=BRIDGE)
        Eb, rb = np.array([3.0e10, 3.6e10]), np.array([8000.0, 7600.0])
        rb_ = coupled.simulate(basis, dict(BRIDGE, **HALF_CAR, E=Eb, rho=rb), veh, v, L / 2, t)
        for i in range(2):
            one = coupled.simulate(basis, dict(BRIDGE, **HALF_CAR, E=Eb[i], rho=rb[i]), veh, v,
                                   L / 2, t)
            assert_allclose(rb_.deflection[i], one.deflection[0], rtol=1e-12, atol=1e-16)
        p = dict(BRIDGE, **HALF_CAR)
        names = ["E", "rho", "m_v"]
        d = coupled.simulate(basis, p, veh, v, L / 2, t, sensitivities=names).d_deflection[0]
        for k, name in enumerate(names):
            h = 1e-6 * p[name]
            wp = coupled.simulate(basis, dict(p, **{name: p[name] + h}), veh, v, L / 2, t)
            wm = coupled.simulate(basis, dict(p, **{name: p[name] - h}), veh, v, L / 2, t)
            fd = (wp.deflection[0] - wm.deflection[0]) / (2 * h)
            assert_allclose(d[k], fd, atol=1e-6 * np.abs(fd).max())
