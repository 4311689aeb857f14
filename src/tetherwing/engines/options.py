"""Solver options shared by every engine."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional


@dataclass(frozen=True)
class SolverOptions:
    """Tolerances, failure detectors and sampling.

    Parameters
    ----------
    method : str
        Runge-Kutta pair, by solve_ivp's name (``engines.methods``): ``DOP853`` (8th order) or ``RK45`` (5th);
        both engines have both.
    rtol, atol : float
        Relative and absolute error tolerances of the integrator.
    rest_theta_dot_rad_s, rest_theta_ddot_rad_s2 : float
        The wing is *at rest* (a stroke that stalled into an equilibrium) when
        |theta'| and |theta''| both fall below these [rad s⁻¹, rad s⁻²].
    thesis_samples : int or None
        N of the thesis metric's ``linspace(t_phase_start, thesis_t_final_s, N)``;
        None: 9000 for the rigid boom and 7000 for the tethered wing (Appendix A).
    thesis_t_final_s : float
        End of that linspace [s] (``tfinal = 2000`` in Appendix A).
    dense_points : int
        Interpolated samples recorded inside each step for the time series.
    tension_points : int
        Samples inside each step for the tension extremes; where one beats both step ends the
        extremum is located on the dense output. The compiled engine leaves them out of a step on
        one smooth piece where the tension moves one way at both ends (a probe a hair inside each
        end tells), at rtol up to 1e-6 (``engines.compiled.measures.ONE_WAY_RTOL``).
    split_kinks : bool
        Stop and restart the integration at every kink of the right-hand side
        (polar nodes, bridle-table grid lines), so that the integrator keeps its order.
    max_steps : int
        Step attempts (accepted or rejected) a phase may take before it fails with
        ``step_budget``: every run ends in bounded time.
    """

    method: str = "DOP853"
    rtol: float = 1e-10
    atol: float = 1e-10
    rest_theta_dot_rad_s: float = 1e-6
    rest_theta_ddot_rad_s2: float = 1e-6
    thesis_samples: Optional[int] = None
    thesis_t_final_s: float = 2000.0
    dense_points: int = 4
    tension_points: int = 2
    split_kinks: bool = True
    max_steps: int = 100_000
