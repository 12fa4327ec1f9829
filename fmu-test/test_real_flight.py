"""The real rocket through fmpy: RocketGuidance flying RocketPlant (measured
state, beta_hold, H = 10 ms, 25 s) with a wind, a canard servo and launch
errors, at 23 and 100 kN (docs/closed-loop.md, "The real rocket").

Each target is met with the units' settings the guide names for it, and
each has its teeth: the same flight without that setting leaves the line
by far more than the bound."""
import math

import numpy as np
import pytest

import rocketsim

H = 0.01
THRUSTS = (23000.0, 100000.0)
# The bundled example shear (resources/wind.csv = data/wind.csv): 10 m/s of
# headwind at 1 km, 3 m/s vertical near the ground.
WIND = {"windTable": "wind.csv"}
# The servo: 15 Hz, zeta 0.7, 300 deg/s, +-15 deg.
SERVO = {"servoFrequency": 15.0, "servoDamping": 0.7, "servoRateLimit": math.radians(300.0),
         "canardLimit": math.radians(15.0)}
LAUNCH = {"gammaError0": math.radians(0.5), "tipOffRate": 0.05}
# The loop for a real rocket (docs/closed-loop.md): 3 rad/s, not the
# default 2 rad/s that is enough for the paper's.
LOOP = {"lineBandwidth": 3.0}


def gust(t, amplitude=15.0, start=8.0, length=1.0):
    """A vertical 1-cos gust of 15 m/s over 1 s, from t = 8 s."""
    if start <= t <= start + length:
        return {"w_z": 0.5 * amplitude * (1.0 - math.cos(2.0 * math.pi * (t - start) / length))}
    return {"w_z": 0.0}


def fly(thrust, plant=None, guidance=None, feedback=False, **kw):
    r = rocketsim.closed_loop_fmpy(thrust=thrust, step=H, measured=True, hold=True, feedback=feedback,
                                   plant_start=plant, guidance_start=guidance, **kw)
    d = np.abs(r["deviation"])
    return d.max(), d[-1], r


@pytest.mark.parametrize("thrust", THRUSTS)
def test_a_wind_known_to_both_units_is_flown_open_loop(thrust):
    """The same windTable in both, loop off: max |deviation| <= 1 cm
    (measured: 2.0e-5 m at 23 kN, 5.0e-5 m at 100 kN). Unknown to the law:
    8.4 m and 55 m."""
    known, _, _ = fly(thrust, plant=WIND, guidance=WIND)
    blind, _, _ = fly(thrust, plant=WIND)
    print(f"T0 = {thrust:.0f} N: known {known:.2e} m, unknown {blind:.2f} m")
    assert known <= 0.01
    assert blind > 1.0


@pytest.mark.parametrize("thrust", THRUSTS)
def test_the_loop_holds_an_unknown_wind_and_gust(thrust):
    """The wind and a 15 m/s vertical 1-cos gust through w_z in the plant
    only, loop on at 3 rad/s: <= 0.1 m (measured 2.1 cm and 5.7 cm; at the
    default 2 rad/s 3.5 cm and 11 cm)."""
    worst, _, _ = fly(thrust, plant=WIND, guidance=LOOP, feedback=True, plant_inputs=gust)
    blind, _, _ = fly(thrust, plant=WIND, plant_inputs=gust)
    print(f"T0 = {thrust:.0f} N: loop on {worst:.3e} m, off {blind:.2f} m")
    assert worst <= 0.1
    assert blind > 1.0


@pytest.mark.parametrize("thrust", THRUSTS)
def test_a_servo_known_to_the_law_is_flown_open_loop(thrust):
    """The servo in the plant, its frequency and damping in the guidance
    (the command fed forward through it), loop off: <= 1 cm (measured
    2.0e-5 m and 8.2e-5 m; not known: 1.0 m and 1.35 m)."""
    known = {"servoFrequency": SERVO["servoFrequency"], "servoDamping": SERVO["servoDamping"]}
    worst, _, _ = fly(thrust, plant=SERVO, guidance=known)
    blind, _, _ = fly(thrust, plant=SERVO)
    print(f"T0 = {thrust:.0f} N: known {worst:.2e} m, unknown {blind:.2f} m")
    assert worst <= 0.01
    assert blind > 0.5


@pytest.mark.parametrize("thrust", THRUSTS)
def test_the_loop_holds_an_unknown_servo(thrust):
    """The servo in the plant only, loop on at 3 rad/s: <= 2 cm (measured
    3.6 mm and 1.1 cm; loop off 1.0 m and 1.35 m)."""
    worst, _, _ = fly(thrust, plant=SERVO, guidance=LOOP, feedback=True)
    blind, _, _ = fly(thrust, plant=SERVO)
    print(f"T0 = {thrust:.0f} N: loop on {worst:.3e} m, off {blind:.2f} m")
    assert worst <= 0.02
    assert blind > 0.5


@pytest.mark.parametrize("thrust", THRUSTS)
def test_the_loop_recovers_the_launch_errors(thrust):
    """Flight path +0.5 deg and a tip-off of 0.05 rad/s, loop on at 3 rad/s:
    max <= 3 m (measured 1.5 m), <= 1 cm at 25 s (1e-7 m); loop off: the
    error grows to the end (130 m and more)."""
    worst, end, _ = fly(thrust, plant=LAUNCH, guidance=LOOP, feedback=True)
    blind, _, _ = fly(thrust, plant=LAUNCH)
    print(f"T0 = {thrust:.0f} N: loop on max {worst:.3f} m, at 25 s {end:.2e} m; off {blind:.1f} m")
    assert worst <= 3.0
    assert end <= 0.01
    assert blind > 50.0


@pytest.mark.parametrize("version", (2, 3))
def test_saturated_says_when_the_command_is_clipped(version):
    """`saturated` (Boolean) through fmi2GetBoolean and fmi3GetBoolean:
    true while the law's beta is beyond canardLimit (0.0405 rad: the law
    starts at 0.0424 and falls below it at 0.3 s at 23 kN), false after;
    `beta` is clipped at the limit meanwhile; a set is refused."""
    path = rocketsim.GUIDANCE if version == 2 else rocketsim.GUIDANCE3
    g = rocketsim.Unit(path, "saturated", {"canardLimit": 0.0405})
    g.initialize(1.0)
    vr = g.vr["saturated"]
    seen = []
    for k in range(100):
        seen.append((bool(g.fmu.getBoolean([vr])[0]), g.get("beta")[0]))
        g.step(k * H, H)
    g_sets = pytest.raises(Exception)
    with g_sets:
        g.fmu.setBoolean([vr], [True])
    g.close()
    flags = [s for s, _ in seen]
    assert flags[0] and not flags[-1], flags
    first_free = flags.index(False)
    assert all(flags[:first_free]) and not any(flags[first_free:]), flags
    assert 0.2 <= first_free * H <= 0.4, first_free
    assert all(abs(b - 0.0405) < 1e-15 for s, b in seen if s)


@pytest.mark.parametrize("version", (2, 3))
def test_a_motor_curve_in_both_units_is_flown_open_loop(version):
    """The notional progressive-regressive motor resources/motor.eng as
    thrustTable in both units, loop off: <= 5 mm off the line (measured
    0.22 mm in both versions); the plant on it flying the law of T0: 4.5 m."""
    motor = {"thrustTable": "motor.eng"}
    r = rocketsim.closed_loop_fmpy(thrust=23000.0, step=H, measured=True, hold=True, plant_start=motor,
                                   guidance_start=motor, version=version)
    blind = rocketsim.closed_loop_fmpy(thrust=23000.0, step=H, measured=True, hold=True, plant_start=motor,
                                       version=version)
    worst, off = np.abs(r["deviation"]).max(), np.abs(blind["deviation"]).max()
    print(f"FMI {version}: the motor in both {worst:.2e} m, in the plant only {off:.2f} m")
    assert worst <= 0.005
    assert off > 1.0


def stop_flight(told, version, stop=0.0405, seconds=6.0):
    """The closed loop (loop on, measured state, beta_hold, 10 ms, 23 kN)
    with both units' canards stopping at `stop` (the law passes it for the
    first half second); RocketGuidance told of the stop or not. The
    deviation, the times, and the last time `saturated` was true."""
    path = (rocketsim.GUIDANCE, rocketsim.PLANT) if version == 2 else (rocketsim.GUIDANCE3, rocketsim.PLANT3)
    g = rocketsim.Unit(path[0], "g", {"stateSource": 2, "lineFeedback": 2, **({"canardLimit": stop} if told else {})})
    p = rocketsim.Unit(path[1], "p", {"canardLimit": stop})
    g.initialize(seconds)
    p.initialize(seconds)
    vr = g.vr["saturated"]
    t_dev, last_saturated = [], 0.0
    for k in range(int(round(seconds / H))):
        t = k * H
        x, v, dev, gamma = p.get("x", "V", "deviation", "gamma")
        t_dev.append((t, dev))
        for name, value in (("x_in", x), ("V_in", v), ("deviation_in", dev), ("gamma_in", gamma)):
            g.set(name, value)
        if g.fmu.getBoolean([vr])[0]:
            last_saturated = t
        p.set("beta", g.get("beta_hold")[0])
        g.step(t, H)
        p.step(t, H)
    g.close()
    p.close()
    return np.array(t_dev), last_saturated


@pytest.mark.parametrize("version", (2, 3))
def test_the_loop_recovers_from_the_canards_stop_without_windup(version):
    """canardLimit below what the law needs for its first half second, in
    both units: told of it (saturated says when), the loop recovers the line
    within 2 s of the stop's end (measured 4.4 mm, from a 27 mm peak), and
    overshoots less than the same loop not told (its integral winds up
    through the stop: measured 7.9 mm against 10.3 mm)."""
    told, end = stop_flight(True, version)
    blind, _ = stop_flight(False, version)
    assert 0.3 <= end <= 0.7, end
    peak = told[np.argmax(np.abs(told[:, 1]))]
    sign = np.sign(peak[1])
    late = told[told[:, 0] >= end + 2.0, 1]
    over_told = np.max(-sign * told[told[:, 0] >= end, 1])
    over_blind = np.max(-sign * blind[blind[:, 0] >= end, 1])
    print(f"FMI {version}: saturated until {end:.2f} s, peak {abs(peak[1]):.3e} m, 2 s after "
          f"{np.max(np.abs(late)):.2e} m, overshoot told {over_told:.2e} m, not told {over_blind:.2e} m")
    assert abs(peak[1]) > 0.01
    assert np.max(np.abs(late)) <= 0.2 * abs(peak[1])
    assert over_told <= 0.8 * over_blind
