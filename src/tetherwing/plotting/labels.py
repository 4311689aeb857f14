"""Axis labels: the symbol and unit of a column or scenario key, kept in one place.

``axis_label("beta2_deg")`` is ``"$\\beta_2$ [°]"`` (matplotlib mathtext), ``text_label("beta2_deg")`` is
``"β₂ [°]"`` (plain Unicode, for Markdown and HTML). Keys may carry their section (``schedule.beta2_deg``).
A name not listed here is labelled from its unit suffix (``_m_s`` -> m/s, ...).
"""

from __future__ import annotations

# name -> (mathtext symbol, Unicode symbol, unit)
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
SYMBOLS = {
    "t_s": (r"time $t$", "time t", "s"),
    "theta_deg": (r"$\theta$", "θ", "°"),
    "theta_rad": (r"$\theta$", "θ", "rad"),
    "theta_dot_rad_s": (r"$\dot\theta$", "θ̇", "rad/s"),
    "length_m": (r"tether length $l$", "tether length l", "m"),
    "reel_speed_m_s": (r"reel speed $\dot l$", "reel speed l̇", "m/s"),
    "beta_deg": (r"$\beta$", "β", "°"),
    "alpha_deg": (r"angle of attack $\alpha$", "angle of attack α", "°"),
    "apparent_wind_m_s": (r"apparent wind $|v_a|$", "apparent wind |v_a|", "m/s"),
    "tension_N": (r"tension $T$", "tension T", "N"),
    "power_W": (r"power $P$", "power P", "W"),
    "electrical_power_W": (r"electrical power $P_{el}$", "electrical power P_el", "W"),
    "energy_J": (r"energy $E$", "energy E", "J"),
    "average_power_W": (r"average power $\bar P$", "average power P̄", "W"),
    "average_power_thesis_W": (r"average power $\bar P$, thesis metric", "average power P̄, thesis metric", "W"),
    "average_power_electrical_W": (r"electrical average power $\bar P_{el}$", "electrical average power P̄_el", "W"),
    "segment_duration_s": ("cycle or set duration", "cycle or set duration", "s"),
    "segment_energy_J": ("energy per cycle or set", "energy per cycle or set", "J"),
    "loyd_ratio": ("Loyd ratio", "Loyd ratio", "-"),
    "tension_max_N": (r"largest tension $T_{max}$", "largest tension T_max", "N"),
    "tension_min_N": (r"smallest tension $T_{min}$", "smallest tension T_min", "N"),
    "negative_tension_s": ("time the tether pushes", "time the tether pushes", "s"),
    "time_s": ("phase duration", "phase duration", "s"),
    "theta_dot_end_rad_s": (r"$\dot\theta$ at the end of the phase", "θ̇ at the end of the phase", "rad/s"),
    "generator_constant_N_m_s": (r"generator constant $k_{gen}$", "generator constant k_gen", "N m s"),
    "reel_in_m_s": (r"reel-in speed $|\dot l_1|$", "reel-in speed |l̇₁|", "m/s"),
    "theta_switch_deg": (r"$\theta_{switch}$", "θ_switch", "°"),
    "theta_switch2_deg": (r"$\theta_{switch,2}$", "θ_switch,2", "°"),
    "theta_end_deg": (r"$\theta_{end}$", "θ_end", "°"),
    "theta_end2_deg": (r"$\theta_{end,2}$", "θ_end,2", "°"),
    "theta_start_deg": (r"$\theta_{start}$", "θ_start", "°"),
    "mass_kg": (r"wing mass $m$", "wing mass m", "kg"),
    "speed_m_s": (r"wind speed $V_\infty$", "wind speed V∞", "m/s"),
    "diameter_m": (r"tether diameter $d$", "tether diameter d", "m"),
}
for _k in range(1, 6):
    SYMBOLS[f"beta{_k}_deg"] = (rf"$\beta_{_k}$", "β" + str(_k).translate(_SUB), "°")
    SYMBOLS[f"reel_speed{_k}_m_s"] = (rf"reel speed $\dot l_{_k}$", "reel speed l̇" + str(_k).translate(_SUB), "m/s")

_SUFFIXES = (("_deg", "°"), ("_rad_s", "rad/s"), ("_m_s", "m/s"), ("_N_m_s", "N m s"), ("_kg", "kg"),
             ("_rad", "rad"), ("_m", "m"), ("_s", "s"), ("_W", "W"), ("_J", "J"), ("_N", "N"))


def _parts(key):
    name = str(key).split(".")[-1]
    if name in SYMBOLS:
        return SYMBOLS[name]
    for suffix, unit in _SUFFIXES:
        if name.endswith(suffix):
            bare = name[: -len(suffix)].replace("_", " ")
            return bare, bare, unit
    bare = name.replace("_", " ")
    return bare, bare, "-"


def axis_label(key):
    """Symbol and unit of ``key`` for a matplotlib axis (mathtext)."""
    sym, _, unit = _parts(key)
    return f"{sym} [{unit}]"


def text_label(key):
    """Symbol and unit of ``key`` as plain Unicode text."""
    _, sym, unit = _parts(key)
    return f"{sym} [{unit}]"


def symbol(key, text=False):
    """The symbol alone (mathtext, or Unicode with ``text``)."""
    sym, usym, _ = _parts(key)
    return usym if text else sym
