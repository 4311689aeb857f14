"""The commands of the ``tetherwing`` program: each name, the module that defines it and its one-line help.

Light on purpose: ``tetherwing --help`` and a mistyped command read this table only, and a command's
module (with numba, numpy and the engine behind it) is imported when that command is run.
"""

COMMANDS = {  # name: (module of tetherwing.cli, one-line help)
    "run": ("run", "simulate a preset or scenario file"),
    "presets": ("catalog", "list the presets, one line each"),
    "show": ("catalog", "print a preset as a complete scenario file that can be edited and run"),
    "parameters": ("catalog", "print the reference of every scenario key (Markdown)"),
    "bridle-table": ("bridle", "compute, export and plot the torque-maximising bridle table"),
    "sweep": ("sweep", "run a parameter sweep (grid, random or Latin hypercube), resumable"),
    "plot-sweep": ("sweep", "plot a sweep: curves against one key, or a map over two"),
    "bench": ("bench", "time both engines at matched accuracy and print the figures"),
    "reproduce": ("reproduce", "write the reproduction report (Markdown, HTML, figures, data)"),
    "optimize": ("optimize", "optimise parameters (DE, CMA-ES, Nelder-Mead) under constraints"),
    "optimal-control": ("optimal_control", "periodic optimal control: the best average power under bounds (needs the ocp "
                        "extra)"),
    "power-curve": ("power_curve", "power curve over wind speed (re-optimised per speed) and annual energy"),
    "robustness": ("robustness", "average power over seeded IEC turbulence, against the steady wind"),
    "analyze": ("analyze", "periodic orbit by Newton shooting, Floquet multipliers, stability, basin"),
    "animate": ("animate", "animate a run: wing, tether, forces, traces (.gif, .mp4, .html)"),
    "schema": ("schema", "print the JSON Schema of scenario files (for editors)"),
}

# the commands that run the engine: the compiled engine says on standard error what it compiles
SIMULATING = ("run", "sweep", "optimize", "analyze", "reproduce", "bench", "power-curve", "robustness", "animate")


def command_help(name):
    """The one-line help of a command."""
    return COMMANDS[name][1]
