"""The bridle actuator: the bridle angle follows its law's command with a lag and a rate limit.

    beta' = clip(fold(beta_cmd - beta) / tau_beta, -omega_max, omega_max)

A first-order lag of time constant tau_beta, saturating at the actuator's largest rate omega_max
(a servo or a winch on the bridle). With the actuator off (tau_beta = 0) the bridle angle is the
command itself, as in the thesis.

A lead compensator (tau_c > 0) stands between the law and the actuator. Its state x follows the
law's command u with the short time constant tau_c, and it sends the actuator x predicted over the
actuator's lag:

    x' = fold(u - x) / tau_c,    beta_cmd - beta = fold(x - beta) + tau_beta x'

(the prediction not folded: it may exceed half a turn while x moves fast).

Below the rate limit, beta' = (x - beta) / tau_beta + x', so (beta - x)' = -(beta - x) / tau_beta:
beta follows x exactly once it is there (from the start, where both are the law's command). The
bridle then lags the law by tau_c instead of tau_beta: an angle of attack held by the
alpha-tracking law is off by about tau_c gamma' instead of tau_beta gamma' (docs/control.md).
"""

from .jit import inlined
from .layout import P_BRIDLE_LEAD, P_BRIDLE_RATE_LIMIT, P_BRIDLE_TIME_CONSTANT, S_LEAD
from .polar import fold_angle


@inlined
def rate_of_error(error, p):
    """d beta / dt [rad s⁻¹] of the actuator for the angle ``error`` [rad] between what it is sent and beta."""
    rate = error / p[P_BRIDLE_TIME_CONSTANT]
    limit = p[P_BRIDLE_RATE_LIMIT]
    return min(max(rate, -limit), limit)


@inlined
def bridle_rate(beta_command, beta, p):
    """d beta / dt [rad s⁻¹] of the actuator sent ``beta_command`` [rad]."""
    return rate_of_error(fold_angle(beta_command - beta), p)


@inlined
def lead_rate(beta_command, y, slots, p):
    """x' [rad s⁻¹] of the lead compensator's state (0 without one)."""
    if slots[S_LEAD] < 0:
        return 0.0
    return fold_angle(beta_command - y[slots[S_LEAD]]) / p[P_BRIDLE_LEAD]


@inlined
def actuated_rate(beta_command, beta, y, slots, p):
    """d beta / dt [rad s⁻¹] behind the actuator: sent the law's command, or x + tau_beta x' behind a lead
    compensator. The prediction tau_beta x' is added to the folded fold(x - beta), not folded with it: it may
    exceed half a turn where x moves fast, and folding it would turn the bridle the wrong way."""
    if slots[S_LEAD] < 0:
        return bridle_rate(beta_command, beta, p)
    x = y[slots[S_LEAD]]
    return rate_of_error(fold_angle(x - beta) + p[P_BRIDLE_TIME_CONSTANT] * lead_rate(beta_command, y, slots, p), p)
