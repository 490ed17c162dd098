"""The AGARD 445.6 weakened wing's flutter test (Yates, AGARD-R-765 / NASA TM-100492: model 3 in
air at NASA Langley's Transonic Dynamics Tunnel) as flow conditions for a speed index.

The speed index V* = U / (b_s omega_alpha sqrt(mu)), mu = m / (rho V_cone), with the experiment's
fixed references b_s = 0.27935 m (root semichord), omega_alpha = 239.3 rad/s (first torsion) and
V_cone = 0.13054 m^3; the wing's mass m follows from mu = 33.465 at rho = 0.4277 kg/m^3 (the
experiment's flutter point at M 0.499). At a given Mach number the run keeps the experiment's test
speed U and varies the density, as the tunnel did: rho = m (V* b_s omega_alpha / U)^2 / V_cone,
the speed of sound a = U / M, the static pressure p = rho a^2 / gamma (air, gamma 1.4).

Test speeds U at each Mach number: Yates, AGARD-R-765 (weakened model 3 in air), for
M 0.499-0.960. The references available here give no speed at M 1.072 and 1.141: there the speed
of sound is taken as 335 m/s (so U = 335 M), an assumption, marked as such wherever it is used.
The experiment's flutter points are given at M 0.499 only (the comparison elsewhere is made
outside this repository, blind).
"""
SEMICHORD = 0.27935  # m, b_s
OMEGA_ALPHA = 239.3  # rad/s
CONE_VOLUME = 0.13054  # m^3
MASS = 33.465 * 0.4277 * CONE_VOLUME  # kg, from the mass ratio at the M 0.499 flutter point
GAMMA = 1.4
ASSUMED_SPEED_OF_SOUND = 335.0  # m/s, where the references give no test speed

TEST_SPEED = {0.499: 172.46, 0.678: 231.37, 0.901: 296.69, 0.954: 307.36, 0.960: 310.96}
ASSUMED = (1.072, 1.141)
MACH_NUMBERS = sorted(TEST_SPEED) + list(ASSUMED)

# The experiment's flutter point at M 0.499 (Yates): the one shown and compared here.
VSTAR_0499, FREQUENCY_RATIO_0499 = 0.4459, 0.5353


def speed(mach):
    """(U m/s, assumed?) at one of the experiment's Mach numbers."""
    for m, u in TEST_SPEED.items():
        if abs(m - mach) < 5e-4:
            return u, False
    if any(abs(m - mach) < 5e-4 for m in ASSUMED):
        return ASSUMED_SPEED_OF_SOUND * mach, True
    raise ValueError(f"M {mach}: not one of the experiment's Mach numbers "
                     f"({', '.join(f'{m:g}' for m in MACH_NUMBERS)}); give --speed U (m/s) for another")


def conditions(mach, vstar, velocity=None):
    """Free-stream density, static pressure and speed for the speed index at this Mach number."""
    u = velocity if velocity else speed(mach)[0]
    density = MASS * (vstar * SEMICHORD * OMEGA_ALPHA / u) ** 2 / CONE_VOLUME
    a = u / mach
    return {"density": density, "pressure": density * a * a / GAMMA, "velocity": u,
            "dynamic_pressure": 0.5 * density * u * u}
