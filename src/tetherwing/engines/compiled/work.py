"""The compiled engine's work arrays, allocated once per run and sized from the plan."""

from collections import namedtuple

import numpy as np

from ...physics.jit import allocating
from ..dop853_tableau import N_STAGES_EXTENDED
from ..policy import N_RES

Work = namedtuple("Work", (
    "K",      # (16, n) stage derivatives of the current step
    "F",      # (7, n) dense-output coefficients of the current step
    "f",      # (n,) dy/dt at the step start
    "y1",     # (n,) state at the step end ...
    "f1",     # ... and dy/dt there
    "ycut",   # (n,) state where the step is cut (an event inside it, else its end) ...
    "fcut",   # ... and dy/dt there
    "ytmp",   # (n,) scratch states ...
    "ftmp",   # ... and derivatives
    "r0",     # (N_RES,) residuals at the step start ...
    "r1",     # ... at its end ...
    "rc",     # ... and at the cut
    "aux",    # (n_aux,) scratch auxiliary outputs
    "aux1",   # auxiliary outputs at the step end ...
    "auxcut", # ... and at the cut
))


@allocating
def allocate(n_state, n_aux):
    """Work arrays for a state of ``n_state`` slots and ``n_aux`` auxiliary outputs."""
    return Work(np.empty((N_STAGES_EXTENDED, n_state)), np.empty((7, n_state)), np.empty(n_state),
                np.empty(n_state), np.empty(n_state), np.empty(n_state), np.empty(n_state), np.empty(n_state),
                np.empty(n_state), np.empty(N_RES), np.empty(N_RES), np.empty(N_RES), np.empty(n_aux),
                np.empty(n_aux), np.empty(n_aux))
