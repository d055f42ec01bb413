"""Independent Python reference implementation of the RailDrive physics (MODEL.md).

Written from /work/shared/spec/MODEL.md alone; it shares no code with the Rust FMU.
"""

from .model import (  # noqa: F401
    OUTPUT_NAMES,
    Inputs,
    Params,
    PiecewiseLinear,
    Result,
    simulate,
)
