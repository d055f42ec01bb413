"""The reference cases (parameters, inputs, stop time) shared by make_traces.py and the tests."""

from reference.model import Inputs, Params, PiecewiseLinear as PL

P0 = 412000.0

CASES = {
    "paper_rigid": dict(
        description="Paper case, rigid axle (statically indeterminate): periodic wind-up and "
                    "slip of wheel 2 (frictional self-oscillation).",
        params=Params(), inputs=None, t_end=60.0),
    "paper_differential": dict(
        description="Paper case with the ideal differential (mechanism = 2): start-up peak, then "
                    "M12 = M13 = k*P, no self-oscillation.",
        params=Params(mechanism=2), inputs=None, t_end=60.0),
    "lubricated_patch": dict(
        description="Rigid axle; rail 3 is lubricated between 10 s and 12 s (f0_3 steps "
                    "0.25 -> 0.05 -> 0.25): the wound-up wheel 3 spins at once, sticks again "
                    "and the relieved wind-up pushes the next slip of wheel 2 past 30 s.",
        params=Params(),
        inputs=Inputs(f0_3=PL([(0.0, 0.25), (10.0, 0.25), (10.0, 0.05), (12.0, 0.05),
                               (12.0, 0.25)])),
        t_end=30.0),
    "torque_pulse": dict(
        description="Rigid axle, motor characteristic off (motor.a = motor.b = 0), tau_ext = "
                    "8000 N m for 0..3 s, then 0: acceleration, one slip of wheel 2 while "
                    "coasting, then the vehicle comes to rest (about 21.4 s) and stays, "
                    "held with wound-up shafts.",
        params=Params(a=0.0, b=0.0),
        inputs=Inputs(tau_ext=PL([(0.0, 8000.0), (3.0, 8000.0), (3.0, 0.0)])),
        t_end=40.0),
    "unequal_loads": dict(
        description="Rigid axle with P2 = 300 kN, P3 = 524 kN from t = 0: the less loaded "
                    "wheel 2 slips, every 10 s.",
        params=Params(),
        inputs=Inputs(P2=PL.constant(300000.0), P3=PL.constant(524000.0)),
        t_end=60.0),
    "liftoff": dict(
        description="Rigid axle; wheel 3 unloads (P3 ramps 412 kN -> 0 over 5.00..5.05 s: the "
                    "moving friction limit frees it at about 5.041 s), turns freely while "
                    "lifted, and touches down (P3 steps back to 412 kN) at 5.06 s while "
                    "spinning: it slips at kinetic friction for about 3 ms, then sticks.",
        params=Params(),
        inputs=Inputs(P3=PL([(0.0, P0), (5.0, P0), (5.05, 0.0), (5.06, 0.0), (5.06, P0)])),
        t_end=15.0),
    "differential_slippery": dict(
        description="Differential (mechanism = 2) with a very slippery rail 3 (f0_3 = 0.002 "
                    "from t = 0): wheel 3 spins from the start-up transient on and sticks "
                    "again only when the vehicle has nearly reached its speed.",
        params=Params(mechanism=2),
        inputs=Inputs(f0_3=PL.constant(0.002)),
        t_end=20.0),
}
