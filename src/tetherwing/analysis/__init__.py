"""Periodic orbits: steady state, Newton shooting on the return map, Floquet multipliers, basins."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Dict, List, Optional

import numpy as np

from ..scenario import as_scenario
from ..simulation import run_scenario
from .returnmap import ReturnMap
from .shooting import FixedPoint, jacobian, newton_fixed_point, verdict


@dataclass
class OrbitAnalysis:
    """The periodic orbit of a scenario and its stability (see ``analyze``)."""

    scenario: str
    section: str
    coordinates: List[str]
    fixed_point: List[float]
    converged: bool
    residual: float
    newton_iterations: int
    period_s: Optional[float]
    average_power_W: Optional[float]
    multipliers: List[complex]
    verdict: str
    steady_state_segments: Optional[int]
    contraction_observed: Optional[float]
    basin: Dict[str, float] = field(default_factory=dict)
    map_evaluations: int = 0
    note: str = ""

    @property
    def spectral_radius(self):
        return float(max(abs(m) for m in self.multipliers)) if self.multipliers else None

    def to_dict(self):
        d = asdict(self)
        d["multipliers"] = [{"re": float(np.real(m)), "im": float(np.imag(m)), "abs": float(abs(m))}
                            for m in self.multipliers]
        d["spectral_radius"] = self.spectral_radius
        return d


def steady_state(result, tol=1e-6):
    """Number of cycles or sets until two consecutive ones agree in average power within ``tol`` (relative)."""
    p = [s.average_power_accurate_W for s in result.segments if s.completed]
    for k in range(1, len(p)):
        if abs(p[k] - p[k - 1]) <= tol * abs(p[k]):
            return k + 1
    return None


def observed_contraction(rmap, x_star, n=4, rel=1e-3, floor=1e-8):
    """|x_{k+1} - x*| / |x_k - x*| from plain iteration after a small push along each coordinate.

    Ratios are taken while the deviation stays above ``floor`` (in units of the coordinate
    scales): below it the integrator's own error dominates.
    """
    ratios = []
    for k in range(x_star.size):
        x = x_star.copy()
        x[k] += rel * rmap.scales[k]
        err = rel
        for _ in range(n):
            if err <= floor:
                break
            x = rmap(x)
            new = float(np.max(np.abs((x - x_star) / rmap.scales)))
            ratios.append(new / err)
            err = new
    return float(max(ratios)) if ratios else None


def basin(rmap, x_star, max_iter=25, tol=1e-7):
    """Largest perturbations (in theta' and, for the tethered wing, in l) from which iteration returns to x*."""
    out = {}

    def converges(x, length=None):
        try:
            if length is not None:
                x = rmap.section(rmap.run(x, length))
            for _ in range(max_iter):
                x = rmap(x)
                if np.max(np.abs((x - x_star) / rmap.scales)) <= tol:
                    return True
        except ValueError:
            return False
        return False

    k = rmap.names.index("theta_dot_rad_s")
    scale = max(abs(x_star[k]), 0.02)
    fractions = (0.01, 0.03, 0.1, 0.3, 1.0, 3.0)
    for sign, label in ((1, "theta_dot_up_rad_s"), (-1, "theta_dot_down_rad_s")):
        reached = 0.0
        for f in fractions:
            x = x_star.copy()
            x[k] += sign * f * scale
            if not converges(x):
                break
            reached = f * scale
        out[label] = reached
    if rmap.kind != "boom-cycle":
        for sign, label in ((1, "length_up_m"), (-1, "length_down_m")):
            reached = 0.0
            for f in fractions:
                dl = sign * f * 0.25 * rmap.length
                if rmap.length + dl <= 1.0 or not converges(x_star.copy(), rmap.length + dl):
                    break
                reached = abs(dl)
            out[label] = reached
    return out


def analyze(scenario, engine="compiled", with_basin=True):
    """Periodic orbit of a repeating scenario by Newton shooting; stability from its Floquet multipliers.

    Parameters
    ----------
    scenario : Scenario, str, os.PathLike or mapping
        A Scenario, a preset name, the path of a scenario file or a mapping of sections
        (``tetherwing.as_scenario``); cycles (rigid boom) or sets (tethered wing) that repeat.
    engine : {'compiled', 'scipy'}
        The engine of every run of the return map.
    with_basin : bool
        Also sample how far off the orbit the motion still returns to it (the slow part).

    Returns
    -------
    OrbitAnalysis
        The fixed point of the cycle-to-cycle or set-to-set return map, the Newton residual and
        iterations, the period and average power on the orbit, the Floquet multipliers and the
        verdict (asymptotically stable, unstable, or not periodic), the steady state of the plain
        run and the basin.

    Examples
    --------
    >>> import tetherwing as tw
    >>> tw.analyze("half-cycle").verdict
    'not periodic'
    """
    sc = as_scenario(scenario)
    if sc.schedule_kind == "half-cycle":
        return OrbitAnalysis(scenario=sc.name, section="none", coordinates=[], fixed_point=[], converged=False,
                             residual=float("nan"), newton_iterations=0, period_s=None, average_power_W=None,
                             multipliers=[], verdict="not periodic", steady_state_segments=None,
                             contraction_observed=None, note="the half-cycle schedule does not repeat, so it has no "
                                                             "return map")
    rmap = ReturnMap(sc, engine=engine)
    key = "cycles" if rmap.kind == "boom-cycle" else "sets"
    plain = run_scenario(sc.with_updates({key: max(int(sc.get(key)), 20)}), engine=engine, record=False)
    steady = steady_state(plain)
    try:
        x0 = rmap.first_section()
        fp = newton_fixed_point(rmap, x0, rmap.scales)
    except ValueError:
        fp = FixedPoint(np.full(len(rmap.names), np.nan), np.full((len(rmap.names),) * 2, np.nan), np.array([]),
                        np.inf, 0, False)
    verdict_text = verdict(fp)
    period = power = contraction = None
    region = {}
    if fp.converged:
        orbit = rmap.run(fp.x)
        seg = orbit.segments[0]
        period, power = seg.duration_s, seg.average_power_accurate_W
        contraction = observed_contraction(rmap, fp.x)
        if with_basin:
            region = basin(rmap, fp.x)
    return OrbitAnalysis(
        scenario=sc.name, section="theta = 0 at the start of a cycle" if rmap.kind == "boom-cycle" else
        "l = l_0 at the end of a retraction", coordinates=rmap.names, fixed_point=[float(v) for v in fp.x],
        converged=bool(fp.converged), residual=float(fp.residual), newton_iterations=int(fp.iterations),
        period_s=period, average_power_W=power, multipliers=list(fp.multipliers), verdict=verdict_text,
        steady_state_segments=steady, contraction_observed=contraction, basin=region,
        map_evaluations=rmap.evaluations, note="" if fp.converged else
        "Newton shooting did not converge (or a cycle or set from an iterate fails)")


__all__ = ["OrbitAnalysis", "ReturnMap", "analyze", "basin", "jacobian", "newton_fixed_point", "steady_state",
           "verdict"]
