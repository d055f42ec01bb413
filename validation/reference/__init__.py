"""Independent Python reference implementation of the RailDrive physics (docs/model.md).

Written from the model specification alone (now kept in the repository as docs/model.md); it
shares no code with the Rust FMU.
"""

from .model import (  # noqa: F401
    OUTPUT_NAMES,
    Inputs,
    Params,
    PiecewiseLinear,
    Result,
    simulate,
)
