"""The flows of the work-precision report with their exact answers: the
reference integration (with the largest error estimate it reported per flow)
and the table of flows of the advection section."""
import math

import numpy as np

import fvbench
import fvexact

A_LINEAR = (0.2, 1.0, 0.0, 0.0, 0.1, 0.5, 0.0, 0.0, 0.1)  # non-normal, tr A = 0.4


class Reference:
    """fvexact.reference with step h, keeping the largest error estimate per
    flow function (errors: name -> estimate) for the report."""

    def __init__(self, h):
        self.h = h
        self.errors = {}

    def __call__(self, f, x, t):
        y, est = fvexact.reference(f, x, t, h=self.h)
        self.errors[f.__name__] = max(self.errors.get(f.__name__, 0.0), est)
        return y


def flows(reference):
    """name: field, exact-field flag, seed centre, radius, T, layers, flow map
    (phi, by `reference` where there is no closed form), whether
    vtkStreamTracer runs beside it, label."""
    analytic = fvbench.analytic
    return {
        "rotation": dict(field=lambda: analytic("Rotation", (-2, 2, -2, 2, -2, 2)), exact_field=False,
                         centre=(1, 0, 0), radius=0.3, T=2 * math.pi, steps=16,
                         phi=lambda x, t: fvexact.rotation(x, t), peer=True,
                         label="solid-body rotation (closed form), one turn"),
        "linear": dict(field=lambda: analytic("Linear", (-6, 6, -6, 6, -6, 6), matrix=A_LINEAR),
                       exact_field=False, centre=(0.3, 0.2, 0.4), radius=0.2, T=4.0, steps=8,
                       phi=lambda x, t: fvexact.linear(x, t, A_LINEAR), peer=True,
                       label="linear v = A x, non-normal A, tr A = 0.4 (exp(A t))"),
        "abc": dict(field=lambda: analytic("ABC", (-20, 20, -20, 20, -20, 20), dims=2),
                    exact_field=True, centre=(0.1, 0.2, 0.3), radius=0.2, T=4.0, steps=20,
                    phi=lambda x, t: reference(fvexact.abc, x, t), peer=False,
                    label="ABC (reference RK4), volume-preserving"),
        "hill": dict(field=lambda: analytic("Hill", (-1.5, 1.5, -1.5, 1.5, -1.5, 1.5), dims=2),
                     exact_field=True, centre=(0.4, 0.1, 0.0), radius=0.15, T=4.0, steps=20,
                     phi=lambda x, t: reference(fvexact.hill, x, t), peer=False,
                     label="Hill's spherical vortex (reference RK4), inside the sphere"),
        "tornado": dict(field=lambda: analytic("Tornado", (0, 1, 0, 1, 0, 1), dims=2),
                        exact_field=True, centre=(0.4, 0.6, 0.05), radius=0.04, T=1.8, steps=30,
                        phi=lambda x, t: reference(fvexact.tornado, x, t), peer=False,
                        label="Crawfis' tornado (reference RK4), the main job's seed and time step"),
    }


def field_velocity(name, x):
    """The velocity of the rotation or (otherwise) the linear flow at x."""
    if name == "rotation":
        return np.stack([-x[:, 1], x[:, 0], 0 * x[:, 2]], axis=1)
    return x @ np.asarray(A_LINEAR).reshape(3, 3).T
