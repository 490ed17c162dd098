#!/usr/bin/python3
"""The Isogai tutorial against linear theory (a ctest integration test): at M 0.3, on the thesis
mesh, the coupled Euler response must be damped at 0.85 times the flutter speed index of
Theodorsen's incompressible theory and divergent at 0.98 times it — both damping estimates
(matrix pencil, logarithmic decrement) agreeing in sign.

Theodorsen's V* for case A comes from tools/flutter/theodorsen.py (2.387). The Euler crossing
at M 0.3 lies near 2.25 (README; interpolated between runs at 2.2 and 2.3: compressibility and the
10 % thickness raise the lift slope), inside the band 2.03-2.34: 10 % above its lower end, 4 %
below its upper one. Compressible linear theory at M 0.3 (tools/flutter/possio.py: 2.280) lies
inside the band too (0.89 and 1.026 times it), 1.3 % above the Euler crossing. Further above, the response grows so fast (zeta < -0.08) that 3 free periods
take it to tens of degrees. Short records: 3 forced cycles at +-0.25 deg, 3 free plunge periods
(about 7 cycles of the 2.3 omega_alpha flutter mode), 100 steps per plunge period.

    low_mach_check.py --build BUILD_DIR --workdir DIR
"""

import sign_check

from tether_flutter.theodorsen import flutter_point  # noqa: E402

from isogai_case import SECTION  # noqa: E402  (Isogai case A)

if __name__ == "__main__":
    theory = flutter_point(**SECTION)["vstar"]
    print(f"Theodorsen (incompressible): flutter at V* {theory:.4f}", flush=True)
    sign_check.main([(factor * theory, f"{factor:.2f} x Theodorsen", damped)
                     for factor, damped in ((0.85, True), (0.98, False))],
                    ["--mach", "0.3", "--mesh", "thesis", "--periods", "6", "--forcing-amplitude", "0.25",
                     "--timeout", "1200"],
                    "low-Mach Isogai check: the Euler flutter point lies between 0.85 and 0.98 times Theodorsen's")
