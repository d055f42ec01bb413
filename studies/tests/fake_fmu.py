"""A stand-in RailVehicle FMU for the tests that need its interface but not its physics.

The archive holds only a modelDescription.xml with the variables of the interface contract
(shared spec VEHICLE.md, sections 4 and 5) that studies can set or read: enough for
Model.load and the schema checks, nothing to run. The tests that run the vehicle use the
real FMU (test_vehicle.py).
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from studies.profiles import RAILVEHICLE

WHEELS = ("A2", "A3", "B2", "B3")
PARAMETERS = (
    "J1", "J2", "J3", "c12", "c13", "b12", "b13", "motor.a", "motor.b",
    *(f"r_{w}" for w in WHEELS), "k", "fk_ratio", "M", "Iy", "Ix", "a", "b", "cx", "cy", "h", "kv", "dv",
    *(f"e_{w}" for w in WHEELS),
)
INPUTS = ("A.tau_ext", "B.tau_ext", *(f"{w}.f0" for w in WHEELS), *(f"{w}.zr" for w in WHEELS))
START = {"kv": "1e8", "dv": "5e5", "M": "168000", "r_A2": "0.4989", "r_B2": "0.4989", "r_A3": "0.5011",
         "r_B3": "0.5011", "a": "2", "b": "0.75", "h": "1.5", "Iy": "560000", "Ix": "182000"}


def vehicle_fmu(path: Path) -> Path:
    """Write the stand-in archive to `path` and return it."""
    rows, index = [], 0

    def variable(name: str, causality: str, body: str, extra: str = "") -> None:
        nonlocal index
        index += 1
        rows.append(f'    <ScalarVariable name="{name}" valueReference="{index}" causality="{causality}"{extra}>'
                    f"{body}</ScalarVariable>")

    variable("mechanism", "parameter", '<Enumeration declaredType="Mechanism" start="1"/>',
             ' variability="fixed"')
    for name in PARAMETERS:
        variable(name, "parameter", f'<Real start="{START.get(name, "0")}"/>', ' variability="fixed"')
    variable("track", "parameter", '<String start=""/>', ' variability="fixed"')
    for name in INPUTS:
        variable(name, "input", '<Real start="0"/>', ' variability="continuous"')
    outputs = []
    for name in RAILVEHICLE.real_outputs:
        variable(name, "output", "<Real/>", ' variability="continuous" initial="calculated"')
        outputs.append(index)
    for name in RAILVEHICLE.integer_outputs:
        variable(name, "output", "<Integer/>", ' variability="discrete" initial="calculated"')
        outputs.append(index)
    xml = "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<fmiModelDescription fmiVersion="2.0" modelName="RailVehicle" guid="{00000000-0000-0000-0000-000000000000}"'
        ' numberOfEventIndicators="0">',
        '  <CoSimulation modelIdentifier="RailVehicle"/>',
        "  <TypeDefinitions>",
        '    <SimpleType name="Mechanism"><Enumeration>'
        '<Item name="rigid_axle" value="1"/><Item name="differential" value="2"/></Enumeration></SimpleType>',
        "  </TypeDefinitions>",
        '  <DefaultExperiment startTime="0" stopTime="3"/>',
        "  <ModelVariables>",
        *rows,
        "  </ModelVariables>",
        "  <ModelStructure>",
        "    <Outputs>",
        *(f'      <Unknown index="{i}" dependencies=""/>' for i in outputs),
        "    </Outputs>",
        "    <InitialUnknowns>",
        *(f'      <Unknown index="{i}" dependencies=""/>' for i in outputs),
        "    </InitialUnknowns>",
        "  </ModelStructure>",
        "</fmiModelDescription>",
    ])
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("modelDescription.xml", xml)
    return path
