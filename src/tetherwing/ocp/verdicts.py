"""Named verdicts of a solve: what IPOPT's return status means, in one word each (no CasADi here)."""

from __future__ import annotations

from collections import Counter

CONVERGED = ("optimal", "acceptable")

IPOPT_VERDICTS = {
    "Solve_Succeeded": "optimal",
    "Solved_To_Acceptable_Level": "acceptable",
    "Infeasible_Problem_Detected": "infeasible",
    "Maximum_Iterations_Exceeded": "max_iterations",
    "Maximum_CpuTime_Exceeded": "time_limit",
    "Maximum_WallTime_Exceeded": "time_limit",
    "Restoration_Failed": "restoration_failed",
    "Invalid_Number_Detected": "non_finite",
    "Search_Direction_Becomes_Too_Small": "search_direction_too_small",
    "Diverging_Iterates": "diverging",
    "User_Requested_Stop": "interrupted",
    "Feasible_Point_Found": "feasible_point",
}

MEANINGS = {
    "optimal": "IPOPT converged to a local optimum within its tolerance",
    "acceptable": "IPOPT stopped at a point within its acceptable (looser) tolerances",
    "infeasible": "IPOPT found the constraints locally infeasible: no periodic motion meets these bounds near "
                  "the starts",
    "max_iterations": "IPOPT reached its iteration limit (--max-iterations) before converging",
    "time_limit": "IPOPT reached its time limit (--time-limit) before converging",
    "restoration_failed": "IPOPT's feasibility restoration failed (often: the bounds cannot be met)",
    "non_finite": "the model returned a non-finite number at an iterate",
    "search_direction_too_small": "IPOPT's steps became too small to make progress",
    "diverging": "IPOPT's iterates diverged",
    "interrupted": "the solve was stopped",
    "feasible_point": "IPOPT found a feasible point but no optimum",
    "ipopt_failed": "IPOPT failed (see the start's message)",
}


def verdict_of_status(status):
    """The verdict of an IPOPT return status (``ipopt_failed`` for any status not listed)."""
    return IPOPT_VERDICTS.get(str(status), "ipopt_failed")


def overall(verdicts):
    """The verdict of a multi-start solve: the best converged start's, else ``infeasible`` when every start says
    so, else the failure most starts share (the first start's on a tie)."""
    for v in verdicts:
        if v in CONVERGED:
            return "optimal" if "optimal" in verdicts else "acceptable"
    if verdicts and all(v == "infeasible" for v in verdicts):
        return "infeasible"
    counts = Counter(verdicts)
    best = max(counts.values())
    return next(v for v in verdicts if counts[v] == best)
