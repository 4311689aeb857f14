"""The drag of the pod and the bridle, lumped at the wing (components/pod.py): (C_D A) / S added to the wing's drag
coefficient, since in a point-mass wing the pod moves with the wing and meets its apparent wind. docs/realistic.md."""

from .jit import inlined
from .layout import P_POD_DRAG


@inlined
def pod_drag_term(y, model, slack, c_d):
    """The term of ``terms.drag_coefficient``: ``c_d`` [-] with (C_D A) / S of the pod and bridle."""
    return c_d + model.params[P_POD_DRAG]
