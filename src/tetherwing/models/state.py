"""Initial state of a run."""

from dataclasses import dataclass


@dataclass(frozen=True)
class InitialState:
    """Where the wing starts.

    Parameters
    ----------
    theta_rad : float
        Tether or boom angle from downwind [rad].
    theta_dot_rad_s : float
        Angular velocity [rad s⁻¹].
    length_m : float
        Tether length [m]; for the rigid boom, the boom length.
    """

    theta_rad: float
    theta_dot_rad_s: float = 0.0
    length_m: float = 1.0
