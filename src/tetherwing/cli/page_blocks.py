"""Generated page blocks that show what a command prints (the layers keep them here, above tetherwing.reproduce).

Importing this module registers them in ``tetherwing.reproduce.pages.BLOCKS``; ``scripts/update_pages.py`` and
``tests/test_pages.py`` import it.
"""

from __future__ import annotations

from ..reproduce.pages import block

#: the power-curve example of the site's wind page: the thesis's RRS as reeling factors, β1 and β2 re-optimised
POWER_CURVE_EXAMPLE = ("power-curve", "rrs", "--reeling-factors", "--wind", "4:16:4", "--vary", "beta1_deg=50:90",
                       "--vary", "beta2_deg=85:105", "--budget", "30", "--weibull", "2,8", "--quiet")


@block("power-curve-example")
def power_curve_example():
    """The example command of docs/site/wind.md and what it prints (run through the command line's main)."""
    import contextlib
    import io

    from .main import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(list(POWER_CURVE_EXAMPLE))
    if code != 0:
        raise RuntimeError(f"tetherwing {' '.join(POWER_CURVE_EXAMPLE)} exited {code}")
    return "\n".join(["```text", "$ tetherwing " + " ".join(POWER_CURVE_EXAMPLE), out.getvalue().rstrip(), "```"])
