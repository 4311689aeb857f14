"""What a component of the model declares, once: an effect beyond the thesis's idealisations.

An ``Effect`` says, in one place, everything the rest of tetherwing needs to know about it: the
scenario keys it adds (``section``, ``fields``: units, ranges, defaults, which are its neutral
values), the systems it applies to, the container it is built into (``build``, from the resolved
scenario data), whether a built one is neutral, how it fills its slots of the parameter vector
(``pack``), the optional states it needs (``states``), what it reports in ``Result.effects``
(``report``), the mean wind the wing met over a run where it changes it (``run_wind_m_s``, Loyd's
wind) and the cross-key rules it imposes (``check``). The schema, the builder, the systems'
parameter vector, ``neutral``, the plan's optional states, ``simulation.effects_of``, Loyd's wind and
the scenario checks loop over ``components.EFFECTS``; none of them names an effect.

Its equations live in ``physics``, as compiled functions of floats; where they act is named here
(``terms``: the hooks of the right-hand sides each term joins, ``components.terms.HOOKS``; ``endings``:
mode events that end the run), and so are its parameter slots (``slots``, with the ``values`` that fill
them). ``scripts/write_effects.py`` numbers the slots and endings into ``physics/layout.py`` and writes
the hooks' chains of terms into ``physics/terms.py``. A module of this package that declares one is registered by being
here (``components.EFFECTS``). docs/architecture.md, "Add a physical effect".
"""

from __future__ import annotations

from ..physics import layout


class Effect:
    """The declaration of an effect (see the module docstring); subclasses set the class attributes and methods."""

    name = ""             # the system's attribute holding its container, and its name in the registry
    order = 0             # its place in the registry (the schema's keys, the reports and the slots follow it)
    slots = ()            # its parameter slots: (name ``P_*``, what it holds [unit]), numbered in the registry's order
                          # into physics/layout.py by scripts/write_effects.py
    terms = ()            # where its equations act: (hook, "module.function" of physics), components.terms.HOOKS
    endings = ()          # its mode events that end the run (components.terms.Ending), numbered into the layout
    own_states = ()       # the optional states it brings (components.terms.State), numbered into the layout after
                          # the built-in ones; their rates are its terms on the ``rates`` hook
    section = ""          # the scenario section its keys live in
    fields = ()           # its keys there (fields.Field), in order
    systems = ("rigid-boom", "tethered-wing")  # the systems (labels) it applies to
    container = None      # the class of its built object; ``container()`` is the neutral one

    def build(self, d, section):
        """Its container from the resolved scenario data ``d`` (``section``: ``d[self.section]``)."""
        raise NotImplementedError

    def neutral(self, obj):
        """Whether ``obj`` leaves the thesis's model as it is, bit for bit."""
        return obj.neutral

    def values(self, obj, system):
        """The values of its ``slots`` for ``obj``, in their order (a neutral ``obj`` for a system it does not apply
        to, so that every slot holds its neutral value) [the slots' units]."""
        return ()

    def pack(self, obj, p, system):
        """Fill its slots of the parameter vector ``p`` with ``values``: each slot found by its name in
        ``physics.layout`` when packed, so that a module declaring a new slot imports before the slot is written
        there."""
        values = tuple(self.values(obj, system))
        if len(values) != len(self.slots):  # a model error: the declaration and its values disagree
            raise RuntimeError(f"effect {self.name}: {len(values)} values for {len(self.slots)} slots")
        for (name, _), v in zip(self.slots, values):
            p[getattr(layout, name)] = v

    def lumped_drag(self, obj, system, length_m):
        """Its share of the wing's drag coefficient [-] for Loyd's upper bound at a tether of ``length_m`` [m]
        (``models.systems.TetheredWing.upper_bound``): 0 for an effect that adds no drag."""
        return 0.0

    def states(self, obj):
        """The optional states (``layout.S_*``) ``obj`` needs."""
        return set()

    def initial(self, obj, y0, model, phase):
        """Set its optional states in the initial state ``y0`` (slots ``model.slots``), for the first ``phase``
        record: where the thesis's model would start."""
        return None

    def report(self, obj):
        """{name: on} entries of ``Result.effects``."""
        return {self.name: not self.neutral(obj)}

    def run_wind_m_s(self, obj, slots, y0, y_end, t_run):
        """The mean wind speed [m s⁻¹] the wing met over a run of ``t_run`` [s] > 0 from the state ``y0`` to ``y_end``
        (optional states at ``slots``, ``model.slots``), where ``obj`` makes it other than the free stream's; None
        where it does not (Loyd's limit is then taken at the free stream's mean, ``simulation.assemble``)."""
        return None

    def check(self, d, wind):
        """Raise ``InputError`` for a combination of keys no run can satisfy (resolved data ``d``; ``wind``: the
        declaration of its wind model, ``scenario.wind_models``, for what the keys alone do not say)."""
        return None

    def check_system(self, obj, system):
        """Raise ``InputError`` where ``obj`` cannot be part of ``system`` (the same rules as ``check``, for a system
        built in Python rather than from a scenario)."""
        return None

    def applies(self, system_label):
        return system_label in self.systems
