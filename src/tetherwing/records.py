"""Frozen records made in bulk: a frozen dataclass built from a complete dict of its fields, without its __init__.

A frozen dataclass's generated ``__init__`` sets every field through ``object.__setattr__``: some 3 us for a
phase of a schedule (8 fields) and 4-8 us for a phase's record (31), which a sweep point pays 39 times each.
``frozen_record`` puts the values in the instance's ``__dict__`` at once (under 1 us), and is the same object:
equal, with the same repr, ``asdict`` and pickle. It is for classes that have no ``__post_init__`` and callers
that give every field, in field order (``tests/test_records.py`` checks the classes it is used for).
"""

from __future__ import annotations


def frozen_record(cls, values):
    """An instance of the frozen dataclass ``cls`` whose fields are ``values`` (a dict of every field, in the
    order of ``dataclasses.fields(cls)``)."""
    obj = object.__new__(cls)
    obj.__dict__.update(values)  # not __dict__ = values: in field order the instance keeps its class's shared keys
    return obj
