"""Auxiliary outputs of the right-hand side at recorded samples (for the time series)."""

import numpy as np

from ..physics import rhs_at
from ..physics.jit import allocating
from ..physics.wind import wind_row
from .plan import phase_spec


@allocating
def aux_at_samples(model, phases, t, y, phase_index, n_aux):
    """(n_samples, n_aux) array of the auxiliary outputs at each sample (t[k], y[k]) of phase phase_index[k]."""
    n = t.shape[0]
    out = np.empty((n, n_aux))
    dydt = np.empty(y.shape[1])
    for k in range(n):
        i = phase_index[k]
        row = wind_row(t[k], model.wind_table, model.wind_knots)
        phase = phase_spec(phases, i, row)
        rhs_at(t[k], y[k], model, phase, np.int64(-1), dydt, out[k])
    return out
