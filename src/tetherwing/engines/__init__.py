"""Integration engines behind one contract: ``engine.run(plan, record) -> EngineOutput``."""

from ..errors import InputError
from .options import SolverOptions
from .output import EngineOutput
from .plan import Plan, build_plan
from .compiled_engine import CompiledEngine
from .scipy_engine import ScipyEngine

ENGINES = {"scipy": ScipyEngine, "compiled": CompiledEngine}
DEFAULT_ENGINE = "compiled"


def get_engine(name):
    """Engine instance by registry name."""
    try:
        return ENGINES[name]()
    except KeyError:
        raise InputError(f"engine: unknown engine {name!r}; choose one of {', '.join(sorted(ENGINES))}") from None


__all__ = ["ENGINES", "DEFAULT_ENGINE", "CompiledEngine", "EngineOutput", "Plan", "ScipyEngine", "SolverOptions", "build_plan",
           "get_engine"]
