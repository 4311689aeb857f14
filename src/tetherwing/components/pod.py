"""The drag of what hangs below the wing: the control unit (pod) and the bridle, lumped at the wing
(``wing.pod_drag_area_m2``).

In a point-mass wing the pod moves with the wing, so it meets the wing's apparent wind v_a and its drag
1/2 rho |v_a|^2 (C_D A)_p acts along v_a, as the wing's own drag does: the wing's drag coefficient grows by
(C_D A)_p / S, which its slot holds (computed once a run, not in the right-hand side). Its term:
``physics.pod.pod_drag_term`` on the ``drag_coefficient`` hook; Loyd's upper bound takes the same share
(``lumped_drag``). docs/realistic.md, "Pod drag".
"""

from __future__ import annotations

from dataclasses import dataclass

from ..fields import _f
from .base import Effect


@dataclass(frozen=True)
class PodDrag:
    """The pod's and bridle's drag, lumped at the wing.

    Parameters
    ----------
    drag_area_m2 : float
        Their drag area (C_D A)_p [m²]: the drag is 1/2 rho |v_a|^2 (C_D A)_p along the apparent wind.
    """

    drag_area_m2: float = 0.0

    @property
    def neutral(self):
        return self.drag_area_m2 == 0.0


class PodEffect(Effect):
    name = "pod"
    order = 70
    terms = (("drag_coefficient", "pod.pod_drag_term"),)
    slots = (("P_POD_DRAG", "(C_D A) / S of the pod and bridle, their share of the wing's drag coefficient [-]"),)
    section = "wing"
    container = PodDrag
    fields = (
        _f("pod_drag_area_m2", "m²", "Drag area (C_D A) of the control unit (pod) and the bridle below the wing, lumped "
           "at the wing: a drag 1/2 rho |v_a|^2 (C_D A) along the apparent wind, that is (C_D A) / S added to the "
           "wing's drag coefficient (Loyd's upper bound takes it too). 0 in the thesis. docs/realistic.md.",
           0.0, 0.0, 1e4),
    )

    def build(self, d, wing):
        return PodDrag(float(wing["pod_drag_area_m2"]))

    def values(self, obj, system):
        return (self.lumped_drag(obj, system, 0.0),)

    def lumped_drag(self, obj, system, length_m):
        return obj.drag_area_m2 / system.wing.area_m2
