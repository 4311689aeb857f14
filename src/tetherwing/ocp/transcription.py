"""Direct collocation of the periodic problem: the NLP's variables, constraints, bounds and objective.

The horizon [0, T_h] (T_h = T/2 for the half period, T for the full one; free) is cut into N equal
intervals of length h = T_h / N. The decision vector, every entry scaled to order 1, is

    w = (T_h, p, x at the 1 + 3 N points, u on the N intervals, z at the 3 N collocation points)

where the states' points are every interval's start and its three Radau points (the last of which is the
next interval's start). The constraints are

- collocation: sum_j C[j, r] x_{k,j} = h f(x_{k,r}, u_k, z_{k,r}, p), r = 1..3, each interval k;
- path: the formulation's bounds at every point, at an interval's start with that interval's control;
- periodicity: x(T_h) = M x(0) over the periodic states, M the mirror signs (identity for the full period);
- phase: theta(0) = theta_0 (0, or -theta_end for one beta per stroke), theta'(0) >= 0 where theta_0 = 0;
- E(0) = 0; the objective is -E(T_h) / T_h, the average power, scaled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .backend import ca
from .collocation import radau
from .formulation import scale_vector


@dataclass
class Grid:
    """Physical values of every decision variable: period, parameters, states, controls, algebraic variables."""

    horizon_s: float
    p: np.ndarray  # (n_p,)
    x: np.ndarray  # (nx, 1 + d N)
    u: np.ndarray  # (nu, N)
    z: np.ndarray  # (nz, d N)


class Transcription:
    """The NLP of a ``Formulation`` on N intervals (see the module docstring).

    Parameters
    ----------
    form : Formulation
    intervals : int
    half : bool
        Mirror-symmetric half period (else the full period).
    theta0 : float
        theta(0) [rad].
    horizon_bounds : (float, float)
        Bounds on T_h [s].
    horizon_scale : float
        Its scale [s].
    power_scale : float
        Scale of the objective [W].
    """

    def __init__(self, form, intervals, half, theta0, horizon_bounds, horizon_scale, power_scale):
        self.form = form
        self.N = int(intervals)
        self.half = bool(half)
        self.theta0 = float(theta0)
        self.col = radau(3)
        self.d = self.col.degree
        self.horizon_bounds = horizon_bounds
        self.horizon_scale = float(horizon_scale)
        self.power_scale = float(power_scale)
        f = form
        self.sx = scale_vector(f.states)
        self.su = scale_vector(f.controls)
        self.sz = scale_vector(f.algebraics)
        self.sp = scale_vector(f.parameters)
        self.n_points = 1 + self.d * self.N
        sizes = [1, f.n_p, f.nx * self.n_points, f.nu * self.N, f.nz * self.d * self.N]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.n_w = int(self.offsets[-1])
        self._build()

    # -- layout --------------------------------------------------------------------------------------------------
    def _split(self, w):
        o = self.offsets
        f = self.form
        T = w[o[0]]
        p = w[o[1]:o[2]]
        X = ca.reshape(w[o[2]:o[3]], f.nx, self.n_points)
        U = ca.reshape(w[o[3]:o[4]], f.nu, self.N)
        Z = ca.reshape(w[o[4]:o[5]], f.nz, self.d * self.N)
        return T, p, X, U, Z

    def times(self, horizon_s):
        """Time of every state point [s]: interval starts and Radau points, then T_h."""
        h = horizon_s / self.N
        t = [(k + self.col.tau[j]) * h for k in range(self.N) for j in range(self.d)]
        return np.array(t + [horizon_s])

    # -- the NLP -------------------------------------------------------------------------------------------------
    def _build(self):
        f = self.form
        N, d, C = self.N, self.d, self.col.C
        w = ca.SX.sym("w", self.n_w)
        Ts, ps, Xs, Us, Zs = self._split(w)
        T = Ts * self.horizon_scale
        p = ps * ca.DM(self.sp) if f.n_p else ps
        X = ca.diag(ca.DM(self.sx)) @ Xs
        U = ca.diag(ca.DM(self.su)) @ Us if f.nu else Us
        Z = ca.diag(ca.DM(self.sz)) @ Zs if f.nz else Zs
        h = T / N
        colloc_cols = [k * d + r for k in range(N) for r in range(1, d + 1)]
        U_col = ca.horzcat(*[U[:, k] for k in range(N) for _ in range(d)]) if f.nu else ca.SX(0, d * N)
        P_col = ca.repmat(p, 1, d * N) if f.n_p else ca.SX(0, d * N)
        F = f.f.map(d * N)
        rates = F(X[:, colloc_cols], U_col, Z, P_col)
        g, lbg, ubg, kinds = [], [], [], []
        # collocation equations, scaled by the states' scales
        inv = ca.DM(1.0 / self.sx)
        for k in range(N):
            for r in range(1, d + 1):
                slope = sum(C[j, r] * X[:, k * d + j] for j in range(d + 1))
                g.append(inv * (slope - h * rates[:, k * d + r - 1]))
                lbg += [0.0] * f.nx
                ubg += [0.0] * f.nx
                kinds += ["collocation"] * f.nx
        # path constraints at every point: interval starts with their control, and the collocation points
        if f.path_constraints:
            start_cols = [k * d for k in range(N)]
            all_cols = start_cols + colloc_cols
            U_all = ca.horzcat(*([U[:, k] for k in range(N)] + [U[:, k] for k in range(N) for _ in range(d)])) \
                if f.nu else ca.SX(0, len(all_cols))
            P_all = ca.repmat(p, 1, len(all_cols)) if f.n_p else ca.SX(0, len(all_cols))
            G = f.path.map(len(all_cols))(X[:, all_cols], U_all, P_all)
            for c, con in enumerate(f.path_constraints):
                g.append(G[c, :].T)
                lbg += [con.lower / con.scale] * len(all_cols)
                ubg += [con.upper / con.scale] * len(all_cols)
                kinds += [con.name] * len(all_cols)
        if f.path_z is not None:
            Gz = f.path_z.map(d * N)(X[:, colloc_cols], U_col, Z, P_col)
            g.append(Gz.T)
            lbg += [0.0] * (d * N)
            ubg += [np.inf] * (d * N)
            kinds += ["generated_above_shaft"] * (d * N)
        # periodicity
        x0, x_end = X[:, 0], X[:, self.n_points - 1]
        for k, mirror in f.periodic_states():
            sign = mirror if self.half else 1.0
            g.append((x_end[k] - sign * x0[k]) / self.sx[k])
            lbg.append(0.0)
            ubg.append(0.0)
            kinds.append("periodic " + f.states[k].name)
        xi = {v.name: k for k, v in enumerate(f.states)}
        energy = X[xi["energy"], self.n_points - 1]
        self.objective = -(energy / T) / self.power_scale
        self.g = ca.vertcat(*g)
        self.lbg = np.array(lbg, dtype=float)
        self.ubg = np.array(ubg, dtype=float)
        self.constraint_kinds = kinds
        self.w = w
        self._bounds()

    def _bounds(self):
        f = self.form
        lo = np.full(self.n_w, -np.inf)
        hi = np.full(self.n_w, np.inf)
        o = self.offsets
        lo[o[0]] = self.horizon_bounds[0] / self.horizon_scale
        hi[o[0]] = self.horizon_bounds[1] / self.horizon_scale
        for k, v in enumerate(f.parameters):
            lo[o[1] + k], hi[o[1] + k] = v.lower / v.scale, v.upper / v.scale
        xl = np.array([v.lower / v.scale for v in f.states])
        xh = np.array([v.upper / v.scale for v in f.states])
        lo[o[2]:o[3]] = np.tile(xl, self.n_points)
        hi[o[2]:o[3]] = np.tile(xh, self.n_points)
        xi = {v.name: k for k, v in enumerate(f.states)}
        # phase and the energy's origin at the first point
        first = o[2]
        lo[first + xi["theta"]] = hi[first + xi["theta"]] = self.theta0
        if self.theta0 == 0.0:
            lo[first + xi["theta_dot"]] = 0.0
        lo[first + xi["energy"]] = hi[first + xi["energy"]] = 0.0
        if "mechanical_energy" in xi:
            lo[first + xi["mechanical_energy"]] = hi[first + xi["mechanical_energy"]] = 0.0
        if f.nu:
            ul = np.array([v.lower / v.scale for v in f.controls])
            uh = np.array([v.upper / v.scale for v in f.controls])
            lo[o[3]:o[4]] = np.tile(ul, self.N)
            hi[o[3]:o[4]] = np.tile(uh, self.N)
        if f.nz:
            zl = np.array([v.lower / v.scale for v in f.algebraics])
            zh = np.array([v.upper / v.scale for v in f.algebraics])
            lo[o[4]:o[5]] = np.tile(zl, self.d * self.N)
            hi[o[4]:o[5]] = np.tile(zh, self.d * self.N)
        self.lbw, self.ubw = lo, hi

    def nlp(self):
        return {"x": self.w, "f": self.objective, "g": self.g}

    # -- values --------------------------------------------------------------------------------------------------
    def pack(self, grid: Grid):
        """The scaled decision vector of physical values ``grid``, clipped into the variables' bounds."""
        o = self.offsets
        w = np.zeros(self.n_w)
        w[o[0]] = grid.horizon_s / self.horizon_scale
        if self.form.n_p:
            w[o[1]:o[2]] = np.asarray(grid.p, dtype=float) / self.sp
        w[o[2]:o[3]] = (np.asarray(grid.x, dtype=float) / self.sx[:, None]).ravel(order="F")
        if self.form.nu:
            w[o[3]:o[4]] = (np.asarray(grid.u, dtype=float) / self.su[:, None]).ravel(order="F")
        if self.form.nz:
            w[o[4]:o[5]] = (np.asarray(grid.z, dtype=float) / self.sz[:, None]).ravel(order="F")
        return np.minimum(np.maximum(w, self.lbw), self.ubw)

    def unpack(self, w):
        """``Grid`` of the scaled decision vector ``w``."""
        w = np.asarray(w, dtype=float).ravel()
        o = self.offsets
        f = self.form
        return Grid(horizon_s=float(w[o[0]] * self.horizon_scale),
                    p=w[o[1]:o[2]] * self.sp if f.n_p else np.zeros(0),
                    x=w[o[2]:o[3]].reshape((f.nx, self.n_points), order="F") * self.sx[:, None],
                    u=w[o[3]:o[4]].reshape((f.nu, self.N), order="F") * self.su[:, None] if f.nu
                    else np.zeros((0, self.N)),
                    z=w[o[4]:o[5]].reshape((f.nz, self.d * self.N), order="F") * self.sz[:, None] if f.nz
                    else np.zeros((0, self.d * self.N)))

    def point_controls(self, grid: Grid):
        """The control in force at every state point (the interval's; at T_h the first one, mirrored)."""
        f = self.form
        cols = [grid.u[:, k] for k in range(self.N) for _ in range(self.d)]
        signs = np.array([v.mirror if self.half else 1.0 for v in f.controls])
        cols.append(signs * grid.u[:, 0] if f.nu else grid.u[:, 0])
        return np.array(cols).T if f.nu else np.zeros((0, self.n_points))

    def collocation_outputs(self, grid: Grid):
        """Every reported quantity at the d N collocation points, each with its own interval's control (the last
        point of an interval is the next one's start, where ``outputs`` takes the next control)."""
        f = self.form
        cols = [k * self.d + r for k in range(self.N) for r in range(1, self.d + 1)]
        U = np.repeat(grid.u, self.d, axis=1) if f.nu else np.zeros((0, len(cols)))
        P = np.repeat(np.asarray(grid.p, dtype=float)[:, None], len(cols), axis=1) if f.n_p \
            else np.zeros((0, len(cols)))
        Z = np.zeros((f.nz, len(cols)))
        vals = np.array(f.outputs.map(len(cols))(grid.x[:, cols], U, Z, P))
        return {name: vals[i] for i, name in enumerate(f.output_names)}

    def outputs(self, grid: Grid):
        """Every reported quantity at every state point, as a dict name -> array (exact electrical power)."""
        f = self.form
        U = self.point_controls(grid)
        Z = np.zeros((f.nz, self.n_points))
        P = np.repeat(np.asarray(grid.p, dtype=float)[:, None], self.n_points, axis=1) if f.n_p \
            else np.zeros((0, self.n_points))
        vals = np.array(f.outputs.map(self.n_points)(grid.x, U, Z, P))
        return {name: vals[i] for i, name in enumerate(f.output_names)}
