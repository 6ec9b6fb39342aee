"""Small loops shared by the numeric-layer tests, written by hand as an independent route."""

import numpy as np


def companion(den, num=(1.0,), sign=-1.0):
    """Controllable canonical form of num(s)/den(s), den monic given by a0..a_{n-1} (ascending);
    sign=-1 puts the relay in negative feedback (u_plant = -sign(sigma))."""
    n = len(den)
    A = np.zeros((n, n))
    A[:-1, 1:] = np.eye(n - 1)
    A[-1, :] = -np.asarray(den, dtype=float)
    B = np.zeros((n, 1))
    B[-1, 0] = sign
    C = np.zeros((1, n))
    C[0, :len(num)] = num
    return A, B, C
