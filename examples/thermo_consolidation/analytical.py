#!/usr/bin/python3
"""Analytical solution of the 1D non-isothermal consolidation (paper Eqs. 58-60, doc/paper_notes.md).

x is the depth below the drained, loaded, heated top of a column of height h; the series carries
2/(xi h), which the paper's print drops because h = 1. Material values are Table 2 as printed with
lambda = 4.41 MPa and G = 9.56 MPa (doc/paper_notes.md).
"""
import math

import numpy as np

H = 1.0
PHI = 0.1647
RHO_S, RHO_L = 2650.0, 1000.0
C_S, C_L = 4200.0, 800.0
KAPPA_S, KAPPA_L = 2.4e6, 0.6e6
BETA_S, BETA_L = 1.5e-5, 2.1e-4
LAMBDA, G = 4.41e6, 9.56e6
K_A, GRAVITY = 1e-3, 9.81

CASES = {1: (10e3, 0.0), 2: (0.0, 50.0), 3: (10e3, 50.0)}  # case: (q_s in Pa, T_s in C)


def constants():
    n_s, n_l = 1 - PHI, PHI
    M = LAMBDA + 2 * G
    C_m = n_s * RHO_S * C_S + n_l * RHO_L * C_L
    kappa_m = n_s * KAPPA_S + n_l * KAPPA_L
    beta = BETA_S * (3 * LAMBDA + 2 * G)
    beta_m = n_s * BETA_S + n_l * BETA_L
    return dict(M=M, kappa=kappa_m / C_m, c=K_A * M / (RHO_L * GRAVITY), beta=beta,
                b=beta - beta_m * M)


def _series(case, t, terms):
    """Constants and the terms of the series of Eqs. 58-60 at time t."""
    q_s, T_s = CASES[case]
    k = constants()
    n = np.arange(terms)
    xi = (2 * n + 1) * math.pi / (2 * H)
    A = k["b"] * T_s / (1 - k["c"] / k["kappa"])
    e_k = np.exp(-xi**2 * k["kappa"] * t)
    e_c = np.exp(-xi**2 * k["c"] * t)
    return q_s, T_s, k["M"], k["beta"], xi, A, e_k, e_c


def solution(case, t, depth, terms=2000):
    """T (C), excess pore pressure p (Pa) at the depths, and the surface displacement (m, up +)."""
    q_s, T_s, M, beta, xi, A, e_k, e_c = _series(case, t, terms)
    depth = np.asarray(depth, dtype=float)
    s = np.sin(np.outer(depth, xi))
    T = T_s * (1 - s @ (2 / (xi * H) * e_k))
    p = s @ (2 / (xi * H) * (A * e_k + (q_s - A) * e_c))
    u = H / M * (beta * T_s - q_s +
                 np.sum(2 / (xi**2 * H**2) * ((A - beta * T_s) * e_k + (q_s - A) * e_c)))
    return T, p, u


def displacement(case, t, depth, terms=2000):
    """Vertical displacement (m, up +) at a depth: u_s minus the strain integrated from the top,
    with eps = (p + beta T - q_s) / M; u(h) = 0 at the fixed base."""
    q_s, T_s, M, beta, xi, A, e_k, e_c = _series(case, t, terms)
    depth = np.asarray(depth, dtype=float)
    integral_sin = (1 - np.cos(np.outer(depth, xi))) / xi
    int_p = integral_sin @ (2 / (xi * H) * (A * e_k + (q_s - A) * e_c))
    int_T = T_s * (depth - integral_sin @ (2 / (xi * H) * e_k))
    return solution(case, t, [0.0], terms)[2] - (int_p + beta * int_T - q_s * depth) / M


if __name__ == "__main__":
    print(constants())
    for case in CASES:
        for t in (0.01, 0.032, 0.1, 0.32, 1.0):
            T, p, u = solution(case, t, [0.4, 1.0])
            print(case, t, T, p, u)
