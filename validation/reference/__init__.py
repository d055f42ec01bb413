"""Independent Python reference implementations: the RailDrive drive (model.py,
docs/model.md) and the RailVehicle vehicle (vehicle.py with frame.py and track.py,
docs/vehicle.md).

Written from the specifications alone (now kept in the repository as docs/model.md and
docs/vehicle.md); they share no code with the Rust FMUs.
"""

from .model import (  # noqa: F401
    OUTPUT_NAMES,
    Inputs,
    Params,
    PiecewiseLinear,
    Result,
    simulate,
)
