#!/usr/bin/python3
"""A 1D model of Frost's heat step with phase change, for trying other forms of the latent heat on
the verification columns of doc/mpm.md before building one into Frost.

usage: heat_step_model.py --profiles PREFIX [--h 0.2] [--dt 1e-4] [--T0 -5] [--top 5]
                          [--forms lumped,consistent,theta=0.5,latent,latent/8,points,clip:latent/8]
                          [--flux points|harmonic|kirchhoff] [--show T:N] [--start T]

The column 0 <= depth <= 9 m starts at T0 and its top is held at `top` from t = 0; the bottom is
insulated. Material: porosity 0.3, Table 2's densities, heat capacities 800 / 4200 / 2060 J/kg/C,
conductivities 2.4 / 0.6 / 2.2 W/m/C times 365 x 86400, the SFCC of Eq. 3 with P0 = 1e5 Pa,
lambda = 0.4 and L = 334 kJ/kg, as `build/freezing_verification` (written anew here: no code is
shared with Frost or the reference).

Frost's step, as the model takes it: two points per cell at a quarter and three quarters of it,
nodal temperatures interpolated linearly to the points, the conduction sum_p V_p kappa(T_p)
grad N_I . grad T_h over the points (Eq. 24), explicit Euler. The forms differ in the energy a node
holds:
  lumped       V_I e(T_I): the energy of the node's mean temperature (Frost's enthalpy form);
  consistent   sum_p V_p N_I(x_p) e(T_h(x_p)): the points' energies, so that the latent heat of
               a cell the front is inside lies where the front is; the new temperatures solve the
               nonlinear system sum_p V_p N_I e(T_h) = E_I by Newton's method at every step;
  theta=X      X consistent + (1 - X) lumped;
  latent       the sensible part lumped (V_I of the energy without latent heat at T_I), the latent
               part consistent;
  latent/K     the same with the latent part integrated over K midpoints per cell instead of the
               two points (the conduction and the printed temperatures stay at the points): a
               Galerkin latent term, with the front resolved within the cell;
  points       the points hold the energy (a FLIP of energy): the nodal temperatures are the
               means of their points' temperatures, each node's change of energy density is
               handed to the points in proportion to N_I, and each point's temperature is that
               of its own energy (the fixed node hands the change that brings its points' mean
               energy, after the step, to that of the boundary temperature).
  clip:FORM    FORM, with each free node's new temperature clipped to the range of the lumped
               temperatures e^-1(E_J / V_J) of the node and its neighbours (the fixed top node
               counting with its boundary temperature, the insulated bottom node with itself
               and the node above): a limiter that keeps a consistent form from warming soil no
               heat reaches (the nodal energies E stay the conserved unknowns; only the
               temperatures they are read as change).
For each form it prints the largest |T - T_ref| over the points at t = 0.05, 0.1, 0.2 and 0.5 s,
against the profiles PREFIX0.05.csv ... PREFIX0.5.csv of `build/freezing_reference column
cells=N T0=.. top=.. times=T profile=PREFIXT.csv`. --show T:N also prints the first N points at
time T (depth, T, T_ref, difference). --start T starts at time T from the reference's values at
the nodes (PREFIX<T>.csv), to tell an error made early from one the front makes as it goes.
"""
import argparse
import copy

import numpy as np

import p1_bounds  # the points' layout and the profiles' reader (same directory)

TIMES = (0.05, 0.1, 0.2, 0.5)

POROSITY = 0.3
RHO_S, RHO_L, RHO_C = 2650.0, 1000.0, 917.0
C_S, C_L, C_C = 800.0, 4200.0, 2060.0
SCALE = 365 * 86400.0
K_S, K_L, K_C = 2.4 * SCALE, 0.6 * SCALE, 2.2 * SCALE
P0, LAMBDA, LATENT = 1e5, 0.4, 334e3
KELVIN = 273.15
A = RHO_C * LATENT / P0
N_EXP = 1 / (1 - LAMBDA)


def saturation(T):
    T = np.asarray(T, float)
    S = np.ones_like(T)
    m = T < 0
    x = -A * np.log1p(T[m] / KELVIN)
    S[m] = (1 + x**N_EXP)**(-LAMBDA)
    return S


def saturation_derivative(T):
    T = np.asarray(T, float)
    d = np.zeros_like(T)
    m = T < 0
    x = -A * np.log1p(T[m] / KELVIN)
    S = (1 + x**N_EXP)**(-LAMBDA)
    # dS/dx without x^(n-1), which is 0/0 at x = 0.
    dS_dx = -LAMBDA * N_EXP * S / (x + x**(1 - N_EXP))
    d[m] = dS_dx * (-A / (T[m] + KELVIN))
    return d


def capacity(T):
    S = saturation(T)
    return (1 - POROSITY) * RHO_S * C_S + POROSITY * (S * RHO_L * C_L + (1 - S) * RHO_C * C_C)


def conductivity(T):
    S = saturation(T)
    return (1 - POROSITY) * K_S + POROSITY * (S * K_L + (1 - S) * K_C)


def apparent_capacity(T):
    return capacity(T) + RHO_C * LATENT * POROSITY * saturation_derivative(T)


def graded_temperatures():
    """-200 ... 100 C, graded towards 0 C (quartic) below it: the tables' grid."""
    cold = -200 * np.linspace(1, 0, 40001)**4
    return np.concatenate([cold, np.linspace(0, 100, 2001)[1:]])


def integral_from_zero(f, T):
    """int_0^T f by trapezoids on the grid T (which holds 0)."""
    v = f(T)
    F = np.concatenate([[0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(T))])
    return F - F[np.searchsorted(T, 0.0)]


class Energy:
    """e(T) = int_0^T C - rho_c L phi (1 - S_l(T)), tabulated (trapezoids on a grid graded towards
    0 C) and interpolated, with its inverse."""

    def __init__(self):
        self.T = graded_temperatures()
        self.e = integral_from_zero(capacity, self.T) - RHO_C * LATENT * POROSITY * (
            1 - saturation(self.T))

    def __call__(self, T):
        return np.interp(T, self.T, self.e)

    def temperature(self, e):
        return np.interp(e, self.e, self.T)


class Sampling:
    """Places x in cells of size h (cell[k] holds x[k]) with weights: nodal values interpolated
    linearly to them, and their values summed back to the nodes with the same shape functions."""

    def __init__(self, x, weight, cell, h, n):
        self.weight, self.cell, self.n = weight, cell, n
        s = (x - cell * h) / h
        self.N0, self.N1 = 1 - s, s

    def at(self, T):
        return self.N0 * T[self.cell] + self.N1 * T[self.cell + 1]

    def scatter(self, values_0, values_1):
        out = np.zeros(self.n + 1)
        np.add.at(out, self.cell, values_0)
        np.add.at(out, self.cell + 1, values_1)
        return out


class Column:
    def __init__(self, h, H=9.0):
        self.n, _, self.points = p1_bounds.layout(h, H)
        self.h = h
        n = self.n
        self.sampling = Sampling(self.points, np.full(len(self.points), h / 2),
                                 (self.points // h).astype(int), h, n)
        self.weight, self.cell = self.sampling.weight, self.sampling.cell
        self.N0, self.N1 = self.sampling.N0, self.sampling.N1
        self.at_points, self.scatter = self.sampling.at, self.sampling.scatter
        self.V = np.full(n + 1, h)
        self.V[0] = self.V[-1] = h / 2
        # Where the consistent (latent) part is integrated: the points, unless with_quadrature().
        self.quadrature = self.sampling

    def with_quadrature(self, K):
        """A copy whose consistent part is integrated over K midpoints per cell."""
        q = copy.copy(self)
        x = np.concatenate([k * self.h + (np.arange(K) + 0.5) * self.h / K for k in range(self.n)])
        q.quadrature = Sampling(x, np.full(len(x), self.h / K), np.repeat(np.arange(self.n), K),
                                self.h, self.n)
        return q

    flux = "points"

    def heat_flow(self, T, Tp=None):
        """The nodal heat flow of Eq. 24, with kappa at the points' temperatures Tp (by default
        interpolated from T). With flux = "harmonic" a cell conducts with the harmonic mean of
        its points' kappa, in series; with flux = "kirchhoff" the flow between two nodes is the
        difference of the Kirchhoff potential int_0^T kappa over h, the exact flow of a steady
        profile through a kappa that depends on T alone (from the nodal temperatures: Tp is not
        used, also with --forms points)."""
        if Tp is None:
            Tp = self.at_points(T)
        if self.flux == "points":
            q = self.weight * conductivity(Tp) * (T[self.cell + 1] - T[self.cell]) / self.h**2
            return self.scatter(q, -q)
        if self.flux == "harmonic":
            inverse = np.zeros(self.n)
            np.add.at(inverse, self.cell, self.weight / conductivity(Tp))
            q = (self.h / inverse) * (T[1:] - T[:-1]) / self.h
        else:
            P = kirchhoff_potential(T)
            q = (P[1:] - P[:-1]) / self.h
        out = np.zeros(self.n + 1)
        out[:-1] += q
        out[1:] -= q
        return out


class KirchhoffPotential:
    """int_0^T kappa, tabulated on the grid of Energy, and interpolated."""

    def __init__(self):
        self.T = graded_temperatures()
        self.P = integral_from_zero(conductivity, self.T)

    def __call__(self, T):
        return np.interp(T, self.T, self.P)


kirchhoff_potential = KirchhoffPotential()


def latent_energy(T):
    return -RHO_C * LATENT * POROSITY * (1 - saturation(T))


def run_points(column, energy, T0, top, dt, start=None):
    """The form 'points': the points hold the energy."""
    c = column
    Tp = np.full(len(c.points), float(T0))
    t_start = 0.0
    if start is not None:
        t_start, T = start
        Tp = c.at_points(T)
    ep = energy(Tp)
    V = c.scatter(c.weight * c.N0, c.weight * c.N1)
    e_top = energy(np.array([float(top)]))[0]
    # The fixed node's change is the one that brings its points' mean energy to e(top), given
    # its neighbour's change (the top cell's points take both): the weights of that balance.
    top_cell = c.cell == 0
    w0 = c.weight[top_cell] * c.N0[top_cell] / V[0]
    own, neighbour = np.sum(w0 * c.N0[top_cell]), np.sum(w0 * c.N1[top_cell])
    t, k, result = t_start, 0, {}
    for t_out in TIMES:
        if t_out <= t_start:
            continue
        while t < t_out - 1e-12:
            T = c.scatter(c.weight * c.N0 * Tp, c.weight * c.N1 * Tp) / V
            T[0] = top
            de = dt * c.heat_flow(T, Tp) / V
            de[0] = (e_top - np.sum(w0 * ep[top_cell]) - de[1] * neighbour) / own
            ep = ep + c.N0 * de[c.cell] + c.N1 * de[c.cell + 1]
            Tp = energy.temperature(ep)
            k += 1
            t = t_start + k * dt
        result[t_out] = Tp.copy()
    return result


def run(column, energy, form, T0, top, dt, start=None):
    clip = form.startswith("clip:")
    if clip:
        form = form[len("clip:"):]
        if form in ("lumped", "points"):
            raise SystemExit(f"heat_step_model.py: form 'clip:{form}': the limiter acts on the "
                             "consistent forms (consistent, theta=X, latent, latent/K)")
    if form == "points":
        return run_points(column, energy, T0, top, dt, start)
    # latent: the sensible part lumped, the latent part consistent.
    latent_only = form == "latent" or form.startswith("latent/")
    theta = 1.0 if latent_only else {"lumped": 0.0, "consistent": 1.0}.get(form)
    if theta is None:
        if not form.startswith("theta="):
            raise SystemExit(f"heat_step_model.py: unknown form '{form}'")
        theta = float(form.split("=")[1])
    if clip and theta == 0:
        raise SystemExit(f"heat_step_model.py: form 'clip:{form}': theta = 0 is the lumped form, "
                         "which the limiter does not act on")
    c = column
    if form.startswith("latent/"):
        K = form.split("/")[1]
        if not K.isdigit() or int(K) < 1:
            raise SystemExit(f"heat_step_model.py: form '{form}': K must be a whole number of "
                             "midpoints per cell, at least 1")
        c = column.with_quadrature(int(K))

    def consistent_part(T):
        return latent_energy(T) if latent_only else energy(T)

    def lumped_part(T):
        return energy(T) - latent_energy(T) if latent_only else energy(T)

    def nodal_energy(T):
        q = c.quadrature
        ep = q.weight * consistent_part(q.at(T))
        lumped = (1.0 if latent_only else 1 - theta) * c.V * lumped_part(T)
        return theta * q.scatter(q.N0 * ep, q.N1 * ep) + lumped

    T = np.full(c.n + 1, float(T0))
    t_start = 0.0
    if start is not None:
        # The reference's values at the nodes at t_start.
        t_start, T = start
        T = T.copy()
    T[0] = top
    E = nodal_energy(T)
    t, k, result = t_start, 0, {}
    for t_out in TIMES:
        if t_out <= t_start:
            continue
        while t < t_out - 1e-12:
            E = E + dt * c.heat_flow(T)
            if theta == 0:
                T = energy.temperature(E / c.V)
            else:
                # Newton on the free nodes 1..n (the Jacobian is tridiagonal and SPD), with
                # steps halved until the residual falls: from 0 C the tangent has no latent heat
                # yet, and full steps cycle across the freezing point.
                R = (nodal_energy(T) - E)[1:]
                for iteration in range(201):
                    if np.max(np.abs(R)) < 1e-12 * c.h * RHO_C * LATENT * POROSITY:
                        break
                    if iteration == 200:
                        raise RuntimeError(f"form {form}: Newton's method did not converge at "
                                           f"t = {t:.6g} s (residual {np.max(np.abs(R)):.3g})")
                    q = c.quadrature
                    Tq = q.at(T)
                    if latent_only:
                        dq = q.weight * (apparent_capacity(Tq) - capacity(Tq))
                        lumped_slope = c.V * capacity(T)
                    else:
                        dq = theta * q.weight * apparent_capacity(Tq)
                        lumped_slope = (1 - theta) * c.V * apparent_capacity(T)
                    diag = q.scatter(dq * q.N0**2, dq * q.N1**2) + lumped_slope
                    off = np.zeros(c.n)
                    np.add.at(off, q.cell, dq * q.N0 * q.N1)
                    J = np.diag(diag[1:]) + np.diag(off[1:], 1) + np.diag(off[1:], -1)
                    step = np.linalg.solve(J, -R)
                    largest = np.max(np.abs(step))
                    if largest > 1:
                        step /= largest
                    for _ in range(40):
                        trial = T.copy()
                        trial[1:] += step
                        R_trial = (nodal_energy(trial) - E)[1:]
                        if np.max(np.abs(R_trial)) < np.max(np.abs(R)):
                            break
                        step /= 2
                    T, R = trial, R_trial
            if clip:
                B = energy.temperature(E / c.V)
                B[0] = top
                lo = np.minimum(np.minimum(B[:-2], B[1:-1]), B[2:])
                hi = np.maximum(np.maximum(B[:-2], B[1:-1]), B[2:])
                T[1:-1] = np.clip(T[1:-1], lo, hi)
                T[-1] = np.clip(T[-1], min(B[-2], B[-1]), max(B[-2], B[-1]))
            T[0] = top
            E[0] = nodal_energy(T)[0]
            k += 1
            t = t_start + k * dt
        result[t_out] = c.at_points(T)
    return result


def reference(prefix, t, points):
    depth, T = p1_bounds.read(f"{prefix}{t:g}.csv")
    return np.interp(points, depth, T)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--profiles", required=True)
    p.add_argument("--h", type=float, default=0.2)
    p.add_argument("--dt", type=float, default=1e-4)
    p.add_argument("--T0", type=float, default=-5.0)
    p.add_argument("--top", type=float, default=5.0)
    p.add_argument("--forms", default="lumped,consistent")
    p.add_argument("--flux", default="points", choices=("points", "harmonic", "kirchhoff"),
                   help="the conduction: kappa at the points (Frost's), the harmonic mean of a "
                   "cell's points, or the Kirchhoff potential's difference")
    p.add_argument("--show", default="")
    p.add_argument("--start", type=float, default=0.0,
                   help="start at this time from the reference's values at the nodes "
                   "(PREFIX<start>.csv) instead of from T0 at t = 0")
    a = p.parse_args()
    column, energy = Column(a.h), Energy()
    column.flux = a.flux
    start = None
    if a.start > 0:
        nodes = np.arange(column.n + 1) * column.h
        start = (a.start, reference(a.profiles, a.start, nodes))
    print(f"# h = {a.h} m, dt = {a.dt} s, T0 = {a.T0}, top {a.top}; largest |T - T_ref| over "
          f"the points (C) at t = {', '.join(f'{t:g}' for t in TIMES)} s")
    for form in a.forms.split(","):
        r = run(column, energy, form, a.T0, a.top, a.dt, start)
        errors = [np.max(np.abs(r[t] - reference(a.profiles, t, column.points)))
                  if t in r else float("nan") for t in TIMES]
        print(f"{form:>12s}  " + "  ".join(f"{e:.3f}" for e in errors))
        if a.show:
            t, count = float(a.show.split(":")[0]), int(a.show.split(":")[1])
            if t not in r:
                raise SystemExit(f"--show {a.show}: the time must be one of the output times "
                                 f"after the start ({', '.join(f'{x:g}' for x in r)})")
            ref = reference(a.profiles, t, column.points)
            for k in range(count):
                print(f"    {column.points[k]:.3f}  {r[t][k]:+.4f}  {ref[k]:+.4f}  "
                      f"{r[t][k] - ref[k]:+.4f}")


if __name__ == "__main__":
    main()
