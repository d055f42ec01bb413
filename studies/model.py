"""What a study needs to know about the FMU: its file, its settable variables, its mechanisms.

The study schema is validated against the FMU itself (its modelDescription.xml), not
against a list copied into this package, so a study cannot drift from the model it runs.
What the model description cannot say (outputs to read, metrics) is in profiles.py.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

from fmpy import read_model_description

from studies.profiles import PROFILES, RAILDRIVE, Profile

BUILD_HINT = RAILDRIVE.build_hint


class ModelError(ValueError):
    """The FMU file is missing or is not the model the study names."""


def default_fmu_path(profile: Profile = RAILDRIVE) -> Path:
    """The FMU a study runs when none is named: $RAILDRIVE_FMU, else the build's output."""
    return profile.default_path()


@dataclass(frozen=True)
class Variable:
    """One model variable, as far as setting it from a study is concerned."""

    name: str
    causality: str  # parameter, input, output, local, ...
    type: str  # Real, Integer, Enumeration, Boolean, String
    start: str | None
    unit: str | None

    @property
    def settable(self) -> bool:
        """Parameters and inputs can be given values before initialization."""
        return self.causality in ("parameter", "input")


@dataclass(frozen=True)
class Model:
    """The FMU file plus the parts of its model description a study is checked against."""

    path: Path
    profile: Profile
    sha256: str
    variables: dict[str, Variable]
    mechanisms: dict[str, int]  # enumeration item name -> value of the `mechanism` parameter
    default_stop_time: float | None

    @classmethod
    def load(cls, path: str | os.PathLike, profile: Profile = RAILDRIVE) -> Model:
        path = Path(path)
        if not path.is_file():
            raise ModelError(f"{profile.name} FMU not found: {path}; {profile.build_hint}, or set {profile.env_var}")
        md = read_model_description(str(path))
        if md.modelName != profile.name:
            known = ", ".join(PROFILES)
            raise ModelError(
                f"{path} is the FMU of model {md.modelName!r}, not {profile.name!r}: name the FMU of the study's "
                f"[study] fmu (known: {known}) or change that key"
            )
        variables = {
            v.name: Variable(v.name, v.causality, v.type, v.start, _unit(v)) for v in md.modelVariables
        }
        mechanisms = {}
        for v in md.modelVariables:
            if v.name == profile.selector and v.declaredType is not None:
                mechanisms = {item.name: int(item.value) for item in v.declaredType.items}
        stop = md.defaultExperiment.stopTime if md.defaultExperiment else None
        return cls(
            path=path,
            profile=profile,
            sha256=hashlib.sha256(path.read_bytes()).hexdigest(),
            variables=variables,
            mechanisms=mechanisms,
            default_stop_time=float(stop) if stop is not None else None,
        )

    @property
    def key(self) -> str:
        """Identifies this FMU build in worker caches (two builds never share an instance)."""
        return self.sha256[:16]

    def names(self, causality: str) -> list[str]:
        """Variable names of one causality, in model-description order (for error messages)."""
        return [v.name for v in self.variables.values() if v.causality == causality]


def _unit(variable) -> str | None:
    """The variable's unit, given on the variable or on its declared type."""
    if variable.unit:
        return variable.unit
    return variable.declaredType.unit if variable.declaredType is not None else None
