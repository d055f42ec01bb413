"""The vehicle reference cases (parameters, inputs, stop time) shared by the tests and tools.

docs/vehicle.md section 9 describes what each one shows.  They are short (3 to 8 s) so the
reference runs them in seconds; a faster motor (motor.a = 40 kN m, against the paper's 7.2)
brings the vehicle to about 0.75 m/s within a second where a case needs distance.
"""

import os

from reference.model import PiecewiseLinear as PL
from reference.vehicle import VehicleInputs, VehicleParams

HERE = os.path.dirname(os.path.abspath(__file__))
DIP_TRACK = os.path.join(HERE, "tracks", "dip_left.csv")
FAST = dict(motor_a=40000.0)


def ramp(*points):
    """A piecewise-linear input through (time, value) points."""
    return PL(list(points))


VEHICLE_CASES = {
    "perfect_track": dict(
        description="Perfect track, paper drives, centred load: P_j = M g / 4 at the start, "
                    "then the traction's weight transfer loads the rear axle.",
        params=VehicleParams(), inputs=VehicleInputs(), t_end=3.0),
    "warp_below": dict(
        description="Wheel A2 mounted 5 mm low (warp W = 5 mm, below lift-off at M g / kv = "
                    "16.5 mm): A2 and B3 carry kv W / 4 more, A3 and B2 that much less.",
        params=VehicleParams(e_A2=0.005), inputs=VehicleInputs(), t_end=3.0),
    "warp_beyond": dict(
        description="Wheel A2 mounted 30 mm low (W = 30 mm, beyond lift-off): the frame rests "
                    "on the diagonal A2-B3 with M g / 2 each, touching A3 (the front wheel of "
                    "the tie) with zero load; traction then rocks it.",
        params=VehicleParams(e_A2=0.03), inputs=VehicleInputs(), t_end=3.0),
    "dip_left": dict(
        description="A 40 mm dip under the left rail (tracks/dip_left.csv, s = 2.3..3.3 m): "
                    "the front left wheel A2 meets it first, the rear left wheel B2 4 m later.",
        params=VehicleParams(track=DIP_TRACK, **FAST), inputs=VehicleInputs(), t_end=8.0),
    "offcentre_differential": dict(
        description="Differential, load off centre (cx = 0.4 m forward, cy = 0.5 m left): the "
                    "right wheels carry little and spin at the start-up.",
        params=VehicleParams(mechanism=2, cx=0.4, cy=0.5, **FAST), inputs=VehicleInputs(),
        t_end=3.0),
    "friction_patch": dict(
        description="Rigid axles wound up by the fast motor; the right rail is lubricated "
                    "(f0 0.25 -> 0.05) under A3 for 1.5..1.8 s and under B3 for 2.0..2.3 s.",
        params=VehicleParams(**FAST),
        inputs=VehicleInputs(**{
            "A3.f0": ramp((0, 0.25), (1.5, 0.25), (1.5, 0.05), (1.8, 0.05), (1.8, 0.25)),
            "B3.f0": ramp((0, 0.25), (2.0, 0.25), (2.0, 0.05), (2.3, 0.05), (2.3, 0.25))}),
        t_end=3.0),
    "rail_ramps": dict(
        description="Rail-height inputs: under A2 the rail ramps down 25 mm over 0.5..1.0 s "
                    "and back over 1.6..1.8 s (A2 lifts off and touches down), under B3 it "
                    "ramps up 5 mm over 0.5..1.5 s.",
        params=VehicleParams(),
        inputs=VehicleInputs(**{
            "A2.zr": ramp((0, 0.0), (0.5, 0.0), (1.0, -0.025), (1.6, -0.025), (1.8, 0.0)),
            "B3.zr": ramp((0, 0.0), (0.5, 0.0), (1.5, 0.005))}),
        t_end=3.0),
}
