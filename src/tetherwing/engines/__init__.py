"""Integration engines behind one contract (``base``): ``engine.run(plan, record) -> EngineOutput``."""

from ..errors import InputError, shown
from .base import Engine
from .compiled import CompiledEngine
from .options import SolverOptions
from .output import EngineOutput
from .plan import Plan, build_plan
from .scipy_engine import ScipyEngine

ENGINES = {"scipy": ScipyEngine, "compiled": CompiledEngine}
DEFAULT_ENGINE = "compiled"


def get_engine(engine=None):
    """An engine instance from a registry name, an ``Engine`` subclass or an instance (None: the default)."""
    if engine is None:
        engine = DEFAULT_ENGINE
    if isinstance(engine, Engine):
        return engine
    if isinstance(engine, type) and issubclass(engine, Engine):
        return engine()
    try:
        return ENGINES[engine]()
    except (KeyError, TypeError):
        raise InputError(f"engine: unknown engine {shown(engine, ENGINES)}; choose one of {', '.join(sorted(ENGINES))}, "
                         "or pass an Engine subclass") from None


__all__ = ["DEFAULT_ENGINE", "ENGINES", "CompiledEngine", "Engine", "EngineOutput", "Plan", "ScipyEngine",
           "SolverOptions", "build_plan", "get_engine"]
