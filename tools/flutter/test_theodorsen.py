#!/usr/bin/python3
"""Checks of the linear (Theodorsen) typical-section flutter solver (run by ctest)."""
import math
import sys

import numpy as np

from tether_flutter.theodorsen import eigenvalues, flutter_point


def main():
    failures = []
    # Hodges & Pierce, "Introduction to Structural Dynamics and Aeroelasticity" (2002), §5.6: a = -1/5,
    # x_alpha = 1/10, mu = 20, r^2 = 6/25, omega_h/omega_alpha = 2/5; Theodorsen's loads (p-k) give
    # U/(b omega_alpha) = 2.170 at omega/omega_alpha = 0.644. Jones' lags approximate C to ~1 %.
    book = flutter_point(mass_ratio=20, a=-0.2, x_alpha=0.1, r_alpha2=6 / 25, frequency_ratio=0.4)
    speed = book["vstar"] * math.sqrt(20)
    print(f"Hodges & Pierce section: U/(b w_a) {speed:.4f} (book 2.170), w/w_a {book['frequency_ratio_to_alpha']:.4f} (0.644)")
    if abs(speed - 2.170) > 0.01 * 2.170 or abs(book["frequency_ratio_to_alpha"] - 0.644) > 0.01:
        failures.append(f"Hodges & Pierce section: {speed}, {book['frequency_ratio_to_alpha']}")
    # Wind off (V* -> 0, mu -> large) the roots are the section's coupled natural frequencies; for
    # Isogai case A the README gives 0.71339 and 5.33770 omega_alpha.
    roots = eigenvalues(1e-4, mass_ratio=1e8, a=-2, x_alpha=1.8, r_alpha2=3.48, frequency_ratio=1)
    found = [r.imag for r in roots]
    print(f"Isogai case A in vacuo: {found[0]:.5f}, {found[1]:.5f} w_a (0.71339, 5.33770)")
    if not np.allclose(found, [0.71339, 5.33770], atol=2e-5):
        failures.append(f"in-vacuo frequencies {found}")
    isogai = flutter_point(mass_ratio=60, a=-2, x_alpha=1.8, r_alpha2=3.48, frequency_ratio=1)
    print(f"Isogai case A, incompressible: V* {isogai['vstar']:.4f} at {isogai['frequency_ratio_to_alpha']:.3f} w_a")
    if failures:
        sys.exit("\n".join(failures))
    print("theodorsen: all checks passed")


if __name__ == "__main__":
    main()
