"""The Runge-Kutta pairs the engines integrate with, declared once (by ``solve_ivp``'s name).

Each is scipy's method of that name: the scipy engine runs scipy's own ``OdeSolver``, the compiled engine its
copy (``engines.compiled``: ``dop853``, ``rk45``) with the same tableau, error norm, step-size controller and first
step. ``code`` is the pair's number in ``RunOptions.method``; the compiled engine is specialised for the pair by
the class of that record (``engines.compiled.stepper``).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Method:
    """One Runge-Kutta pair.

    Parameters
    ----------
    name : str
        solve_ivp's name.
    code : int
        The compiled engine's number for it.
    order, estimator_order : int
        Order of the step and of its error estimator (the step-size controller's exponent is
        -1 / (estimator_order + 1), the first step's ``order`` is the estimator's, as in scipy).
    step_evaluations : int
        Right-hand-side evaluations of one step (the first stage is the last step's FSAL evaluation).
    dense_evaluations : int
        Extra evaluations its dense output needs (0: it is built from the step's stages).
    dense_degree : int
        Degree of the dense output's polynomial.
    description, source : str
        What it is, and where its coefficients come from.
    """

    name: str
    code: int
    order: int
    estimator_order: int
    step_evaluations: int
    dense_evaluations: int
    dense_degree: int
    description: str
    source: str

    @property
    def error_exponent(self):
        return -1.0 / (self.estimator_order + 1.0)


METHODS = {m.name: m for m in (
    Method("DOP853", 0, 8, 7, 12, 3, 7, "Dormand and Prince's 8(5,3) pair: 12 stages, a 7th-order dense output from "
           "3 more", "Hairer, Norsett and Wanner, Solving Ordinary Differential Equations I, 2nd ed., section II.5 "
           "(scipy's copy of the tableau, data/dop853_tableau.json)"),
    Method("RK45", 1, 5, 4, 6, 0, 4, "Dormand and Prince's 5(4) pair: 6 stages and the FSAL evaluation, a 4th-order "
           "dense output from the same stages", "Dormand and Prince, J. Comput. Appl. Math. 6 (1980) 19-26; the "
           "dense output of Shampine, Math. Comp. 46 (1986) 135-150 (engines.rk45_tableau, as exact fractions)"),
)}
DOP853 = METHODS["DOP853"].code
RK45 = METHODS["RK45"].code
